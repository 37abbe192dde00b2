#include "tfdRegionSmoothing.h"

#include "RegionSmoothing.h"
#include "SurfaceSmoothing.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(tfdRegionSmoothing);

std::string tfdRegionSmoothing::Edit(const tfd::TriangleMesh& mesh,
  const std::vector<std::int64_t>& region, bool, std::vector<double>& mu, std::vector<double>& u,
  std::vector<double>& v)
{
  tfd::SmoothingOptions options;
  options.iterations = this->Iterations;
  options.weights =
    this->Weights == COTANGENT ? tfd::LaplacianWeights::Cotangent : tfd::LaplacianWeights::Uniform;
  return tfd::SmoothRegion(mesh, region, { mu.data(), u.data(), v.data() }, options);
}

std::string tfdRegionSmoothing::EditSurface(const tfd::SurfaceTransport& transport,
  const tfd::PolarMapper&, const std::vector<std::int64_t>& region, bool, tfd::SurfaceField& field)
{
  tfd::SmoothingOptions options;
  options.iterations = this->Iterations;
  options.weights =
    this->Weights == COTANGENT ? tfd::LaplacianWeights::Cotangent : tfd::LaplacianWeights::Uniform;
  return tfd::SmoothSurfaceRegion(transport, region, field, options);
}

void tfdRegionSmoothing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "Weights: " << (this->Weights == COTANGENT ? "cotangent" : "uniform") << "\n";
}
