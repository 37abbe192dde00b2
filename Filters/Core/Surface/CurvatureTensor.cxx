#include "CurvatureTensor.h"

#include "Parallel.h"

#include <Eigen/Dense>

#include <cmath>
#include <complex>

namespace tfd
{

namespace
{
using Id = SurfaceMesh::Id;
using Vec3 = Eigen::Vector3d;
constexpr double HalfPi = 1.57079632679489661923;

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
// corner and a quarter for the two others.
void CornerAreas(const SurfaceMesh& mesh, Id t, const Vec3 edges[3], double area, double weight[3])
{
  for (int k = 0; k < 3; ++k)
  {
    if (mesh.CornerAngle(t, k) > HalfPi)
    {
      for (int c = 0; c < 3; ++c)
      {
        weight[c] = c == k ? 0.5 * area : 0.25 * area;
      }
      return;
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    // Corner k's edges are edge k (to k + 1, opposite corner k + 2) and edge k + 2 (from k + 2,
    // opposite corner k + 1); each contributes |e|^2 cot(opposite angle) / 8.
    const int next = (k + 1) % 3, last = (k + 2) % 3;
    weight[k] = 0.125 *
      (edges[k].squaredNorm() / std::tan(mesh.CornerAngle(t, last)) +
        edges[last].squaredNorm() / std::tan(mesh.CornerAngle(t, next)));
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
  CornerAreas(mesh, t, edges, mesh.TriangleArea(t), f.weight);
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
  const double length = std::abs(z);
  return length > 0.0 ? z / length : std::complex<double>(1.0, 0.0);
}
} // namespace

CurvatureTensorField CurvatureTensor(const SurfaceMesh& mesh)
{
  const Id nt = mesh.NumberOfTriangles(), np = mesh.NumberOfPoints();
  std::vector<FaceForm> faces(static_cast<std::size_t>(nt));
  ParallelFor(
    0, nt,
    [&](Id first, Id last) {
      for (Id t = first; t < last; ++t)
      {
        faces[t] = FitFace(mesh, t);
      }
    },
    1024);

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
        const Vec3 n = AsVec3(mesh.VertexNormal(p)), x = AsVec3(mesh.FrameX(p));
        std::complex<double> w(0.0, 0.0);
        double mu = 0.0, total = 0.0;
        // Around p's fan counterclockwise (SurfaceMesh::BuildFans' order), to its end on a
        // boundary or back to the first triangle.
        Id t = mesh.VertexTriangle(p);
        int k = mesh.VertexCorner(p);
        const Id start = t;
        do
        {
          const FaceForm& f = faces[t];
          // A tensor at angle theta from the face's t is at theta - phi from the vertex's x.
          const std::complex<double> turn = std::conj(FrameTurn(n, x, f));
          w += f.weight[k] * f.w * turn * turn;
          mu += f.weight[k] * f.mu;
          total += f.weight[k];
          const int previous = (k + 2) % 3;
          const Id next = mesh.Neighbor(t, previous);
          if (next < 0)
          {
            break;
          }
          k = mesh.NeighborEdge(t, previous);
          t = next;
        } while (t != start);
        w /= total;
        mu /= total;
        const double theta = 0.5 * std::arg(w);
        out.tensor.u[p] = w.real();
        out.tensor.v[p] = w.imag();
        out.tensor.mu[p] = mu;
        out.k1[p] = mu + std::abs(w);
        out.k2[p] = mu - std::abs(w);
        out.major[p] = mesh.Direction(p, theta);
        out.minor[p] = mesh.Direction(p, theta + HalfPi);
      }
    },
    256);
  return out;
}

} // namespace tfd
