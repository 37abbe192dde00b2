#include "Separatrices.h"

#include <cmath>
#include <limits>
#include <utility>

namespace tfd
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

// u sin 2theta - v cos 2theta on the ray at theta; odd under theta -> theta + pi.
double Misalignment(const std::array<double, 4>& g, double theta)
{
  const double c = std::cos(theta), s = std::sin(theta);
  const double u = g[0] * c + g[1] * s, v = g[2] * c + g[3] * s;
  return u * std::sin(2 * theta) - v * std::cos(2 * theta);
}

double Alignment(const std::array<double, 4>& g, double theta)
{
  const double c = std::cos(theta), s = std::sin(theta);
  const double u = g[0] * c + g[1] * s, v = g[2] * c + g[3] * s;
  return u * std::cos(2 * theta) + v * std::sin(2 * theta);
}
} // namespace

std::array<double, 4> LinearField(
  const TriangleMesh& mesh, const double* u, const double* v, TriangleMesh::Id t)
{
  const auto p = mesh.Triangle(t);
  const auto a = mesh.Point(p[0]);
  const auto b = mesh.Point(p[1]);
  const auto c = mesh.Point(p[2]);
  const double x1 = b[0] - a[0], y1 = b[1] - a[1], x2 = c[0] - a[0], y2 = c[1] - a[1];
  const double det = x1 * y2 - x2 * y1;
  auto gradient = [&](const double* f, double& gx, double& gy) {
    const double f1 = f[p[1]] - f[p[0]], f2 = f[p[2]] - f[p[0]];
    gx = (f1 * y2 - f2 * y1) / det;
    gy = (x1 * f2 - x2 * f1) / det;
  };
  std::array<double, 4> g{};
  gradient(u, g[0], g[1]);
  gradient(v, g[2], g[3]);
  return g;
}

std::vector<double> SignChangeRoots(
  const std::function<double(double)>& f, double span, int samples)
{
  std::vector<double> roots;
  double prevTheta = 0.0, prev = f(0.0);
  if (prev == 0.0)
  {
    roots.push_back(0.0);
  }
  for (int k = 1; k <= samples; ++k)
  {
    const double theta = span * k / samples;
    const double value = f(theta);
    if (value == 0.0)
    {
      if (k < samples)
      {
        roots.push_back(theta);
      }
    }
    else if (prev != 0.0 && !std::isnan(prev) && !std::isnan(value) &&
      (prev < 0.0) != (value < 0.0))
    {
      double lo = prevTheta, hi = theta;
      for (int it = 0; it < 60; ++it)
      {
        const double mid = 0.5 * (lo + hi);
        const double m = f(mid);
        if (std::isnan(m))
        {
          break;
        }
        ((m < 0.0) == (prev < 0.0) ? lo : hi) = mid;
      }
      roots.push_back(0.5 * (lo + hi));
    }
    prevTheta = theta;
    prev = value;
  }
  return roots;
}

std::vector<double> SeparatrixAngles(const std::array<double, 4>& g, EigenFamily family)
{
  // The cubic's real roots, as sign changes of the misalignment over [0, pi) (a vertical root,
  // d = 0, is one like any other).
  const std::vector<double> roots =
    SignChangeRoots([&](double theta) { return Misalignment(g, theta); }, Pi, 720);
  // Each line has one major ray (aligned) and, opposite, one minor ray.
  std::vector<double> angles;
  for (double root : roots)
  {
    const bool majorHere = Alignment(g, root) > 0.0;
    angles.push_back(majorHere == (family == EigenFamily::Major) ? root : root + Pi);
  }
  return angles;
}

std::vector<double> RadialSeparatrixAngles(
  const EigenvectorField& field, double x, double y, double radius)
{
  const TriangleMesh& mesh = field.Mesh();
  TriangleMesh::Id hint = mesh.Locate(x, y);
  // w on the ray at theta, turned by -2 theta: its imaginary part is the misalignment, its real
  // part the alignment of the major eigenvector with the ray. False outside the mesh.
  auto turned = [&](double theta, double& re, double& im) {
    const double c = std::cos(theta), s = std::sin(theta);
    const TriangleMesh::Id t = mesh.Locate(x + radius * c, y + radius * s, hint);
    if (t < 0)
    {
      return false;
    }
    hint = t;
    double u, v;
    field.Deviator(t, x + radius * c, y + radius * s, u, v);
    const double c2 = c * c - s * s, s2 = 2.0 * s * c;
    re = u * c2 + v * s2;
    im = v * c2 - u * s2;
    return true;
  };
  const std::vector<double> roots = SignChangeRoots(
    [&](double theta) {
      double re, im;
      return turned(theta, re, im) ? im : std::numeric_limits<double>::quiet_NaN();
    },
    2.0 * Pi, 720);
  // A major ray where the major eigenvector points along the ray, a minor one where it is across.
  std::vector<double> angles;
  for (double root : roots)
  {
    double re, im;
    if (turned(root, re, im) && re != 0.0 && (re > 0.0) == (field.Family() == EigenFamily::Major))
    {
      angles.push_back(root);
    }
  }
  return angles;
}

bool HasSeparatrices(DegenerateType type)
{
  return type == DegenerateType::Wedge || type == DegenerateType::Trisector ||
    type == DegenerateType::Saddle || type == DegenerateType::HigherNegative;
}

std::vector<Separatrix> TraceSeparatrices(const TriangleMesh& mesh, const double* u,
  const double* v, const std::vector<DegeneratePoint>& points, bool major, bool minor,
  const TraceOptions& options)
{
  std::vector<std::array<double, 2>> xy;
  for (const DegeneratePoint& p : points)
  {
    xy.push_back({ p.x, p.y });
  }
  const StopPoints stops(std::move(xy)); // sorted once for every separatrix
  std::vector<Separatrix> out;
  for (int f = 0; f < 2; ++f)
  {
    if ((f == 0 && !major) || (f == 1 && !minor))
    {
      continue;
    }
    const EigenFamily family = f == 0 ? EigenFamily::Major : EigenFamily::Minor;
    const EigenvectorField field(mesh, u, v, family);
    TraceOptions o = options;
    o.family = family;
    for (std::size_t s = 0; s < points.size(); ++s)
    {
      const DegeneratePoint& p = points[s];
      if (!HasSeparatrices(p.type))
      {
        continue;
      }
      // A first-order point's rays from its triangle's linear field; a merged one's (several
      // triangles, the field not linear across them) where the eigenvector is radial on a circle
      // around the cluster.
      const bool firstOrder =
        p.type == DegenerateType::Wedge || p.type == DegenerateType::Trisector;
      const double eps = (firstOrder ? 0.05 : RadialSeparatrixRadius) * mesh.TypicalEdgeLength();
      const std::vector<double> rays = firstOrder
        ? SeparatrixAngles(LinearField(mesh, u, v, p.triangle), family)
        : RadialSeparatrixAngles(field, p.x, p.y, eps);
      for (double angle : rays)
      {
        const double dir[2] = { std::cos(angle), std::sin(angle) };
        // Start out along the ray: at p itself the eigenvector is undefined, and inside a
        // merged cluster it follows the first-order points, not the pattern.
        Separatrix sep;
        sep.seed = s;
        sep.family = family;
        sep.trace = TraceHyperstreamline(field, p.x + eps * dir[0], p.y + eps * dir[1], dir, o,
          stops, s);
        sep.trace.xy.insert(sep.trace.xy.begin(), { p.x, p.y });
        sep.trace.length += eps;
        out.push_back(std::move(sep));
      }
    }
  }
  return out;
}

} // namespace tfd
