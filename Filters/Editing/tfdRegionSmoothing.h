/**
 * @class   tfdRegionSmoothing
 * @brief   Laplacian smoothing of a tensor field inside a region, the outside held fixed
 *
 * Paper 1, section VI-B2: every tensor component is smoothed at the points of the region (a
 * polygon, point ids or cell ids; see tfdFieldEdit) while all other values (on and outside the
 * region's boundary) stay exactly as they were. Iterations 0 (the default) gives the harmonic
 * fill (on images multigrid conjugate gradients, on meshes Eigen's sparse LDL^T), n > 0 that
 * many Gauss-Seidel sweeps. Weights: cotangent (default; the 5-point Laplacian on images)
 * or uniform over mesh edges. A region is required.
 */
#ifndef tfdRegionSmoothing_h
#define tfdRegionSmoothing_h

#include "tfdFieldEdit.h"
#include "tfdFiltersEditingModule.h" // for export macro

class TFDFILTERSEDITING_EXPORT tfdRegionSmoothing : public tfdFieldEdit
{
public:
  static tfdRegionSmoothing* New();
  vtkTypeMacro(tfdRegionSmoothing, tfdFieldEdit);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** 0: exact harmonic fill (default); n > 0: n Gauss-Seidel sweeps. */
  vtkSetClampMacro(Iterations, int, 0, 1000000);
  vtkGetMacro(Iterations, int);
  ///@}

  enum WeightTypes
  {
    COTANGENT = 0,
    UNIFORM = 1
  };
  ///@{
  /** Laplacian weights: cotangent (default) or uniform. */
  vtkSetClampMacro(Weights, int, COTANGENT, UNIFORM);
  vtkGetMacro(Weights, int);
  void SetWeightsToCotangent() { this->SetWeights(COTANGENT); }
  void SetWeightsToUniform() { this->SetWeights(UNIFORM); }
  ///@}

protected:
  tfdRegionSmoothing() = default;
  ~tfdRegionSmoothing() override = default;

  std::string Edit(const tfd::TriangleMesh& mesh, const std::vector<std::int64_t>& region,
    bool whole, std::vector<double>& mu, std::vector<double>& u, std::vector<double>& v) override;
  std::string EditSurface(const tfd::SurfaceTransport& transport, const tfd::PolarMapper& mapper,
    const std::vector<std::int64_t>& region, bool whole, tfd::SurfaceField& field) override;
  bool AllowsWholeField() const override { return false; }

  int Iterations = 0;
  int Weights = COTANGENT;

private:
  tfdRegionSmoothing(const tfdRegionSmoothing&) = delete;
  void operator=(const tfdRegionSmoothing&) = delete;
};

#endif
