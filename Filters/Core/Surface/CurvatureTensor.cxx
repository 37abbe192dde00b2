#include "CurvatureTensor.h"

#include "Parallel.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>

namespace tfd
{

namespace
{
using Id = SurfaceMesh::Id;
using Vec3 = Eigen::Vector3d;

Vec3 AsVec3(const SurfaceMesh::Vector& v)
{
  return { v[0], v[1], v[2] };
}

// One triangle's second fundamental form in its own frame (t along its first edge, b = n x t),
// as the deviator w and mean mu of II, and the Voronoi area of each corner.
struct FaceForm
{
  Vec3 t, b, n;
  std::complex<double> w;
  double mu = 0.0;
  double weight[3] = { 0.0, 0.0, 0.0 };
};

// Meyer, Desbrun, Schroeder and Barr's mixed area of each corner: the Voronoi region of the
// corner inside the triangle where no angle is obtuse, else half the triangle for the obtuse
// corner and a quarter for the two others. edges[k] runs from corner k to corner k + 1.
void CornerAreas(const Vec3 edges[3], double area, double weight[3])
{
  // The cosine's sign and the cotangent of the angle at each corner, from its two edges.
  double dot[3];
  for (int k = 0; k < 3; ++k)
  {
    dot[k] = -edges[k].dot(edges[(k + 2) % 3]);
  }
  for (int k = 0; k < 3; ++k)
  {
    if (dot[k] < 0.0)
    {
      for (int c = 0; c < 3; ++c)
      {
        weight[c] = c == k ? 0.5 * area : 0.25 * area;
      }
      return;
    }
  }
  // cot = cos / sin = dot / |cross| = dot / (2 area). Corner k's edges are edge k (opposite
  // corner k + 2) and edge k + 2 (opposite corner k + 1); each adds |e|^2 cot(opposite) / 8.
  for (int k = 0; k < 3; ++k)
  {
    const int next = (k + 1) % 3, last = (k + 2) % 3;
    weight[k] =
      (edges[k].squaredNorm() * dot[last] + edges[last].squaredNorm() * dot[next]) / (16.0 * area);
  }
}

FaceForm FitFace(const SurfaceMesh& mesh, Id t)
{
  const auto corners = mesh.Triangle(t);
  Vec3 edges[3], normalChange[3];
  for (int k = 0; k < 3; ++k)
  {
    const Id from = corners[k], to = corners[(k + 1) % 3];
    edges[k] = AsVec3(mesh.Point(to)) - AsVec3(mesh.Point(from));
    normalChange[k] = AsVec3(mesh.VertexNormal(to)) - AsVec3(mesh.VertexNormal(from));
  }
  FaceForm f;
  f.n = AsVec3(mesh.TriangleNormal(t));
  f.t = edges[0].normalized();
  f.b = f.n.cross(f.t);
  // II = [[e, m], [m, g]] with II (u, v) = (dn.t, dn.b) for each edge (u, v) = (e.t, e.b): the
  // rows (u, v, 0) and (0, u, v), solved through the normal equations.
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Vec3 rhs = Vec3::Zero();
  for (int k = 0; k < 3; ++k)
  {
    const double u = edges[k].dot(f.t), v = edges[k].dot(f.b);
    const double du = normalChange[k].dot(f.t), dv = normalChange[k].dot(f.b);
    normal(0, 0) += u * u;
    normal(0, 1) += u * v;
    normal(1, 1) += u * u + v * v;
    normal(1, 2) += u * v;
    normal(2, 2) += v * v;
    rhs += Vec3(u * du, v * du + u * dv, v * dv);
  }
  normal(1, 0) = normal(0, 1);
  normal(2, 1) = normal(1, 2);
  const Vec3 form = normal.ldlt().solve(rhs);
  f.w = { 0.5 * (form[0] - form[2]), form[1] };
  f.mu = 0.5 * (form[0] + form[2]);
  CornerAreas(edges, 0.5 * edges[0].cross(edges[1]).norm(), f.weight);
  return f;
}

// e^{i phi}, phi the angle from the face's t to vertex p's frame x once the vertex's tangent
// plane is turned onto the face's plane by the least rotation taking the vertex normal to the
// face normal (Rodrigues: R x = c x + a x x + a (a.x) / (1 + c), a = n_p x n_f, c = n_p.n_f).
std::complex<double> FrameTurn(const Vec3& np, const Vec3& xp, const FaceForm& f)
{
  const double c = np.dot(f.n);
  Vec3 x = xp - f.n * xp.dot(f.n); // the frame's x projected, where the planes face apart
  if (c > -1.0 + 1e-9)
  {
    const Vec3 axis = np.cross(f.n);
    x = c * xp + axis.cross(xp) + axis * (axis.dot(xp) / (1.0 + c));
  }
  const std::complex<double> z(x.dot(f.t), x.dot(f.b));
  // sqrt(norm) rather than abs: hypot's care for extreme magnitudes costs more than the rest.
  const double length = std::sqrt(std::norm(z));
  return length > 0.0 ? z / length : std::complex<double>(1.0, 0.0);
}
} // namespace

CurvatureTensorField CurvatureTensor(const SurfaceMesh& mesh)
{
  const Id nt = mesh.NumberOfTriangles(), np = mesh.NumberOfPoints();
  // Each corner's share of its vertex's average: the triangle's form turned into the vertex's
  // frame, times the corner's area, and the area. Computed triangle by triangle (the triangle's
  // data at hand, the vertices' reads independent of each other), then summed per vertex in
  // corner order, so the sums do not depend on how the threads split the work.
  struct Share
  {
    std::complex<double> w;
    double mu, weight;
  };
  std::vector<Share> shares(static_cast<std::size_t>(3 * nt));
  ParallelFor(
    0, nt,
    [&](Id first, Id last) {
      for (Id t = first; t < last; ++t)
      {
        const FaceForm f = FitFace(mesh, t);
        const auto corners = mesh.Triangle(t);
        for (int k = 0; k < 3; ++k)
        {
          const Id p = corners[k];
          // A tensor at angle theta from the face's t is at theta - phi from the vertex's x.
          const std::complex<double> turn =
            std::conj(FrameTurn(AsVec3(mesh.VertexNormal(p)), AsVec3(mesh.FrameX(p)), f));
          shares[3 * t + k] = { f.weight[k] * f.w * turn * turn, f.weight[k] * f.mu, f.weight[k] };
        }
      }
    },
    1024);
  std::vector<Share> sums(static_cast<std::size_t>(np), Share{ { 0.0, 0.0 }, 0.0, 0.0 });
  const auto& corners = mesh.Connectivity();
  for (std::size_t c = 0; c < shares.size(); ++c)
  {
    Share& sum = sums[corners[c]];
    sum.w += shares[c].w;
    sum.mu += shares[c].mu;
    sum.weight += shares[c].weight;
  }

  CurvatureTensorField out;
  out.tensor.u.resize(static_cast<std::size_t>(np));
  out.tensor.v.resize(static_cast<std::size_t>(np));
  out.tensor.mu.resize(static_cast<std::size_t>(np));
  out.k1.resize(static_cast<std::size_t>(np));
  out.k2.resize(static_cast<std::size_t>(np));
  out.major.resize(static_cast<std::size_t>(np));
  out.minor.resize(static_cast<std::size_t>(np));
  ParallelFor(
    0, np,
    [&](Id first, Id last) {
      for (Id p = first; p < last; ++p)
      {
        const std::complex<double> w = sums[p].w / sums[p].weight;
        const double mu = sums[p].mu / sums[p].weight;
        // The major direction at half the deviator's angle: cos and sin of it by the half-angle
        // formulas, so no trigonometry (x and y as in SurfaceMesh::Direction).
        const double rho = std::sqrt(std::norm(w));
        const double c2 = rho > 0.0 ? w.real() / rho : 1.0;
        const double c = std::sqrt(std::max(0.0, 0.5 * (1.0 + c2))),
                     s = std::copysign(std::sqrt(std::max(0.0, 0.5 * (1.0 - c2))), w.imag());
        const Vec3 x = AsVec3(mesh.FrameX(p)), y = AsVec3(mesh.VertexNormal(p)).cross(x);
        const Vec3 major = c * x + s * y, minor = c * y - s * x;
        out.tensor.u[p] = w.real();
        out.tensor.v[p] = w.imag();
        out.tensor.mu[p] = mu;
        out.k1[p] = mu + rho;
        out.k2[p] = mu - rho;
        out.major[p] = { major[0], major[1], major[2] };
        out.minor[p] = { minor[0], minor[1], minor[2] };
      }
    },
    1024);
  return out;
}

} // namespace tfd
