/**
 * @class   tfdPointMovement
 * @brief   moves one degenerate point to a target, and nothing else
 *
 * Paper 1, section VI-B3. The point is given by its id in tfdDegeneratePoints' output for the
 * input field (default, merged clusters), or by a position (the nearest point is taken). The
 * field is refilled inside a region around the point and the target (docs/editing.md) so that
 * exactly one degenerate point of the same index sits at the target and no other appears or
 * moves (by more than a small fraction of its cell, where the region has to grow past it to meet
 * the field smoothly). An impossible move is an error and the output is empty. On a surface field
 * the point goes to SurfaceTarget, by the planar edit on a geodesic polar chart (docs/editing.md).
 */
#ifndef tfdPointMovement_h
#define tfdPointMovement_h

#include "tfdFieldEdit.h"
#include "tfdFiltersEditingModule.h" // for export macro

class TFDFILTERSEDITING_EXPORT tfdPointMovement : public tfdFieldEdit
{
public:
  static tfdPointMovement* New();
  vtkTypeMacro(tfdPointMovement, tfdFieldEdit);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The point by degenerate point id (default -1: unset). */
  vtkSetMacro(PointId, int);
  vtkGetMacro(PointId, int);
  ///@}

  /** Or by position: the point nearest (x, y). Used when the id is unset. */
  void SetPosition(double x, double y);
  /** On a surface: the point nearest (x, y, z). */
  void SetSurfacePosition(double x, double y, double z);

  ///@{
  /** Where the point goes. Default (0, 0). */
  vtkSetVector2Macro(Target, double);
  vtkGetVector2Macro(Target, double);
  ///@}

  ///@{
  /** On a surface, where the point goes: the surface point nearest (x, y, z). Default (0, 0, 0). */
  vtkSetVector3Macro(SurfaceTarget, double);
  vtkGetVector3Macro(SurfaceTarget, double);
  ///@}

  ///@{
  /**
   * The least radius of the region the edit changes, in the field's units (default 0: as small
   * as a smooth edit allows). Negative is an error.
   */
  vtkSetMacro(MinimumRadius, double);
  vtkGetMacro(MinimumRadius, double);
  ///@}

  /** How many of the field's points the last update changed. */
  vtkGetMacro(ChangedPoints, vtkIdType);

protected:
  tfdPointMovement() = default;
  ~tfdPointMovement() override = default;

  std::string Edit(const tfd::TriangleMesh& mesh, const std::vector<std::int64_t>& region,
    bool whole, std::vector<double>& mu, std::vector<double>& u, std::vector<double>& v) override;
  std::string EditSurface(const tfd::SurfaceTransport& transport, const tfd::PolarMapper& mapper,
    const std::vector<std::int64_t>& region, bool whole, tfd::SurfaceField& field) override;

  int PointId = -1;
  double Position[2] = { 0.0, 0.0 };
  bool UsePosition = false;
  double Target[2] = { 0.0, 0.0 };
  double SurfaceTarget[3] = { 0.0, 0.0, 0.0 };
  double PositionZ = 0.0;

  double MinimumRadius = 0.0;
  vtkIdType ChangedPoints = 0;

private:
  tfdPointMovement(const tfdPointMovement&) = delete;
  void operator=(const tfdPointMovement&) = delete;
};

#endif
