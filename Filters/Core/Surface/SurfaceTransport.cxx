#include "SurfaceTransport.h"

#include "Error.h"
#include "detail/TriangleIndex.h"

#include <string>

namespace tfd
{

SurfaceTransport::SurfaceTransport(const SurfaceMesh& mesh)
  : Mesh_(&mesh)
{
  const Id nt = mesh.NumberOfTriangles();
  this->Octants.resize(static_cast<std::size_t>(3 * nt));
  this->Turns_.resize(static_cast<std::size_t>(nt));
  for (Id t = 0; t < nt; ++t)
  {
    double omega = -detail::SurfacePi, around = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      omega += mesh.PolarCornerAngle(t, k);
      const double twice = this->TwiceConnection(t, k);
      around += twice;
      this->Octants[3 * t + k] = static_cast<float>(twice / (0.25 * detail::SurfacePi));
    }
    const double turns = detail::Round((2.0 * omega - around) * (0.5 / detail::SurfacePi));
    if (!(turns >= -127.0 && turns <= 127.0))
    {
      throw Error("triangle " + std::to_string(t) + " has a curvature of no finite number of turns");
    }
    this->Turns_[t] = static_cast<signed char>(turns);
  }
}

double SurfaceTransport::TwiceConnection(Id t, int k) const
{
  // From the triangle with the lower id (or the only one), negated for the other.
  const Id n = this->Mesh_->Neighbor(t, k);
  return n < 0 || t < n ? 2.0 * this->Mesh_->Connection(t, k)
                        : -2.0 * this->Mesh_->Connection(n, this->Mesh_->NeighborEdge(t, k));
}

void SurfaceTransport::CornerValues(
  const double* u, const double* v, Id t, std::complex<double> w[3]) const
{
  const auto p = this->Mesh_->Triangle(t);
  // Corner 1 comes back along edge 0 (-2 rho_01), corner 2 forward along edge 2 (2 rho_20).
  w[0] = { u[p[0]], v[p[0]] };
  w[1] = std::complex<double>(u[p[1]], v[p[1]]) * std::polar(1.0, -this->TwiceConnection(t, 0));
  w[2] = std::complex<double>(u[p[2]], v[p[2]]) * std::polar(1.0, this->TwiceConnection(t, 2));
}

int SurfaceTransport::TriangleIndex(const double* u, const double* v, Id t) const
{
  const auto p = this->Mesh_->Triangle(t);
  double theta[3], twiceRho[3];
  for (int k = 0; k < 3; ++k)
  {
    theta[k] = detail::Argument(u[p[k]], v[p[k]]);
    twiceRho[k] = this->TwiceConnection(t, k);
  }
  return this->Turns_[t] - detail::ArgumentTurns(theta, twiceRho);
}

} // namespace tfd
