/**
 * @class   tfdHyperstreamlines
 * @brief   hyperstreamlines of a planar tensor field, from seeds or evenly spaced
 *
 * Traces curves tangent to the major or minor eigenvector field, in both directions from each
 * seed (the halves joined into one polyline), resolving the eigenvectors' sign ambiguity step by
 * step. Seeds are the points of input 1, or, with SetSeedingToEvenlySpaced, chosen so that the
 * lines are about Separation apart and cover the domain (after Jobard and Lefer).
 *
 * Lines stop at the domain boundary, near a degenerate point (found internally as
 * tfdDegeneratePoints finds them, with MergeClusters and MergeRadius), at MaximumLength, when
 * they close on themselves or run into a cycle, and, evenly spaced, when they come closer than
 * Separation / 2 to another line.
 * Output: polylines with cell arrays SeedPointId (-1 for evenly spaced seeds), Family,
 * Termination and TerminationName (the forward end) and TerminationBackward.
 */
#ifndef tfdHyperstreamlines_h
#define tfdHyperstreamlines_h

#include "tfdFiltersTopologyModule.h" // for export macro
#include "tfdTopologyAlgorithm.h"

#include <memory> // for std::unique_ptr

class TFDFILTERSTOPOLOGY_EXPORT tfdHyperstreamlines : public tfdTopologyAlgorithm
{
public:
  static tfdHyperstreamlines* New();
  vtkTypeMacro(tfdHyperstreamlines, tfdTopologyAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The seed points (input 1), used with SetSeedingToSeeds. */
  void SetSeedConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  enum Seeding
  {
    SEEDS = 0,
    EVENLY_SPACED = 1
  };
  ///@{
  /** Where lines start: the seed points of input 1 (default) or evenly spaced. */
  vtkSetClampMacro(Seeding, int, SEEDS, EVENLY_SPACED);
  vtkGetMacro(Seeding, int);
  void SetSeedingToSeeds() { this->SetSeeding(SEEDS); }
  void SetSeedingToEvenlySpaced() { this->SetSeeding(EVENLY_SPACED); }
  ///@}

  ///@{
  /** 0: major eigenvector field (default), 1: minor. */
  vtkSetClampMacro(Family, int, 0, 1);
  vtkGetMacro(Family, int);
  ///@}

  ///@{
  /**
   * Distance between evenly spaced lines, in the field's units (default 0: 1/30 of the domain's
   * diagonal).
   */
  vtkSetClampMacro(Separation, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Separation, double);
  ///@}

  ///@{
  /**
   * Runge-Kutta step in typical edge lengths (default 0.25); maximum length of each half, in the
   * field's units (default 0: four times the domain's diagonal).
   */
  vtkSetClampMacro(StepSize, double, 1e-3, 10.0);
  vtkGetMacro(StepSize, double);
  vtkSetClampMacro(MaximumLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumLength, double);
  ///@}

  ///@{
  /**
   * Stop lines near degenerate points (default on), found with MergeClusters and MergeRadius.
   */
  vtkSetMacro(StopAtDegeneratePoints, bool);
  vtkGetMacro(StopAtDegeneratePoints, bool);
  vtkBooleanMacro(StopAtDegeneratePoints, bool);
  ///@}

protected:
  tfdHyperstreamlines();
  ~tfdHyperstreamlines() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Seeding = SEEDS;
  int Family = 0;
  double Separation = 0.0;
  double StepSize = 0.25;
  double MaximumLength = 0.0;
  bool StopAtDegeneratePoints = true;

private:
  /// RequestData's surface half: lines in 3D from the seeds (each snapped to its nearest
  /// vertex's triangle) or evenly spaced over the surface.
  int TraceOnSurface(vtkDataSet* seeds, vtkPolyData* output);

  tfdHyperstreamlines(const tfdHyperstreamlines&) = delete;
  void operator=(const tfdHyperstreamlines&) = delete;

  struct Buffers; // output arrays reused between executions
  std::unique_ptr<Buffers> Scratch;
};

#endif
