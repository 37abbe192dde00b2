#include "SurfaceSmoothing.h"

#include "SurfaceRegion.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <complex>
#include <unordered_map>

namespace tfd
{

namespace
{
using Id = SurfaceMesh::Id;
using Complex = std::complex<double>;

// Half the cotangent of the angle at corner o of the 3D triangle (i, j, o): the share of edge
// (i, j) this triangle gives.
double HalfCotangent(const SurfaceMesh& mesh, Id i, Id j, Id o)
{
  const auto a = mesh.Point(i), b = mesh.Point(j), c = mesh.Point(o);
  const double u[3] = { a[0] - c[0], a[1] - c[1], a[2] - c[2] };
  const double v[3] = { b[0] - c[0], b[1] - c[1], b[2] - c[2] };
  const double cross[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0] };
  return 0.5 * (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) /
    std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
}

// One edge from a region vertex: the neighbour, the edge's weight, and the factor that carries
// the neighbour's value into the region vertex's frame.
struct Link
{
  Id to;
  double weight;
  Complex carry;
};

struct Stencil
{
  std::unordered_map<Id, std::size_t> local; ///< region vertex -> its row
  std::vector<std::vector<Link>> rows;
};

Stencil BuildStencil(
  const SurfaceTransport& transport, const std::vector<Id>& region, LaplacianWeights weights)
{
  const SurfaceMesh& mesh = transport.Mesh();
  Stencil s;
  s.local.reserve(region.size());
  for (std::size_t r = 0; r < region.size(); ++r)
  {
    s.local[region[r]] = r;
  }
  std::vector<std::unordered_map<Id, Link>> links(region.size());
  for (Id t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const auto v = mesh.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      // Edge k from corner k (i) to corner k + 1 (j), opposite corner k + 2.
      const Id i = v[k], j = v[(k + 1) % 3], o = v[(k + 2) % 3];
      const auto ri = s.local.find(i), rj = s.local.find(j);
      if (ri == s.local.end() && rj == s.local.end())
      {
        continue;
      }
      const double weight =
        weights == LaplacianWeights::Cotangent ? HalfCotangent(mesh, i, j, o) : 0.5;
      const double twice = transport.TwiceConnection(t, k); // 2 rho_ij
      const auto add = [&](std::size_t row, Id to, Complex carry) {
        auto [it, fresh] = links[row].try_emplace(to, Link{ to, 0.0, carry });
        // Uniform: each edge weighs 1, however many triangles share it.
        it->second.weight = weights == LaplacianWeights::Uniform ? 1.0 : it->second.weight + weight;
      };
      if (ri != s.local.end())
      {
        add(ri->second, j, std::polar(1.0, -twice)); // w_j seen from i
      }
      if (rj != s.local.end())
      {
        add(rj->second, i, std::polar(1.0, twice)); // w_i seen from j
      }
    }
  }
  s.rows.resize(region.size());
  for (std::size_t r = 0; r < region.size(); ++r)
  {
    for (const auto& entry : links[r])
    {
      s.rows[r].push_back(entry.second);
    }
    std::sort(s.rows[r].begin(), s.rows[r].end(),
      [](const Link& a, const Link& b) { return a.to < b.to; });
  }
  return s;
}

// The harmonic fill of the values x (Scalar: Complex for w, with the carry factors; double for
// mu, without) by sparse LDL^T.
template <typename Scalar, typename Value, typename Store>
std::string Fill(const Stencil& s, const std::vector<Id>& region, Value value, Store store)
{
  const Eigen::Index n = static_cast<Eigen::Index>(region.size());
  std::vector<Eigen::Triplet<Scalar>> entries;
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> b = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>::Zero(n);
  for (std::size_t r = 0; r < region.size(); ++r)
  {
    double total = 0.0;
    for (const Link& l : s.rows[r])
    {
      total += l.weight;
      Scalar carry;
      if constexpr (std::is_same_v<Scalar, Complex>)
      {
        carry = l.carry;
      }
      else
      {
        carry = 1.0;
      }
      const auto it = s.local.find(l.to);
      if (it != s.local.end())
      {
        entries.emplace_back(static_cast<Eigen::Index>(r),
          static_cast<Eigen::Index>(it->second), -l.weight * carry);
      }
      else
      {
        b[static_cast<Eigen::Index>(r)] += l.weight * carry * value(l.to);
      }
    }
    entries.emplace_back(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(r), Scalar(total));
  }
  Eigen::SparseMatrix<Scalar> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Scalar>> solver(a);
  if (solver.info() != Eigen::Success)
  {
    return "the smoothing system could not be factored (a mesh with badly shaped triangles? "
           "try uniform weights)";
  }
  const Eigen::Matrix<Scalar, Eigen::Dynamic, 1> x = solver.solve(b);
  if (solver.info() != Eigen::Success || !x.allFinite())
  {
    return "the smoothing solve failed";
  }
  for (std::size_t r = 0; r < region.size(); ++r)
  {
    store(region[r], x[static_cast<Eigen::Index>(r)]);
  }
  return {};
}
} // namespace

std::string CheckSurfaceField(const SurfaceMesh& mesh, const SurfaceField& field)
{
  const std::size_t n = static_cast<std::size_t>(mesh.NumberOfPoints());
  if (field.u.size() != n || field.v.size() != n || (!field.mu.empty() && field.mu.size() != n))
  {
    return "the field has " + std::to_string(field.u.size()) + " values for a mesh of " +
      std::to_string(n) + " vertices: it belongs to another mesh";
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    if (!std::isfinite(field.u[k]) || !std::isfinite(field.v[k]) ||
      (!field.mu.empty() && !std::isfinite(field.mu[k])))
    {
      return "the field's value at vertex " + std::to_string(k) + " is not finite";
    }
  }
  return {};
}

std::string SmoothSurfaceRegion(const SurfaceTransport& transport, const std::vector<Id>& region,
  SurfaceField& field, const SmoothingOptions& options)
{
  const SurfaceMesh& mesh = transport.Mesh();
  if (std::string why = CheckSurfaceField(mesh, field); !why.empty())
  {
    return why;
  }
  std::vector<Id> checked;
  if (std::string why = SurfaceRegionOfVertices(mesh, region, checked); !why.empty())
  {
    return why;
  }
  const Stencil s = BuildStencil(transport, region, options.weights);
  bool anchored = false;
  for (const auto& row : s.rows)
  {
    for (const Link& l : row)
    {
      anchored = anchored || !s.local.count(l.to);
    }
  }
  if (!anchored)
  {
    return "the region covers the whole surface (or a whole part of it), so nothing outside it "
           "holds its values";
  }
  if (options.iterations > 0)
  {
    for (int it = 0; it < options.iterations; ++it)
    {
      for (std::size_t r = 0; r < region.size(); ++r)
      {
        Complex sum = 0.0;
        double mu = 0.0, total = 0.0;
        for (const Link& l : s.rows[r])
        {
          sum += l.weight * l.carry * Complex(field.u[l.to], field.v[l.to]);
          mu += field.mu.empty() ? 0.0 : l.weight * field.mu[l.to];
          total += l.weight;
        }
        if (total > 0.0)
        {
          field.u[region[r]] = sum.real() / total;
          field.v[region[r]] = sum.imag() / total;
          if (!field.mu.empty())
          {
            field.mu[region[r]] = mu / total;
          }
        }
      }
    }
    return {};
  }
  // Solved into copies, so that a failure leaves the field as it was.
  SurfaceField result = field;
  std::string why = Fill<Complex>(
    s, region, [&](Id p) { return Complex(field.u[p], field.v[p]); },
    [&](Id p, Complex w) {
      result.u[p] = w.real();
      result.v[p] = w.imag();
    });
  if (why.empty() && !field.mu.empty())
  {
    why = Fill<double>(
      s, region, [&](Id p) { return field.mu[p]; }, [&](Id p, double m) { result.mu[p] = m; });
  }
  if (why.empty())
  {
    field = std::move(result);
  }
  return why;
}

double SurfaceHarmonicResidual(const SurfaceTransport& transport, const std::vector<Id>& region,
  const SurfaceField& field, LaplacianWeights weights)
{
  const Stencil s = BuildStencil(transport, region, weights);
  double worstW = 0.0, scaleW = 0.0, worstMu = 0.0, scaleMu = 0.0;
  for (std::size_t r = 0; r < region.size(); ++r)
  {
    const Id i = region[r];
    const Complex wi(field.u[i], field.v[i]);
    Complex lw = 0.0;
    double lmu = 0.0;
    for (const Link& l : s.rows[r])
    {
      const Complex wj(field.u[l.to], field.v[l.to]);
      lw += l.weight * (l.carry * wj - wi);
      scaleW = std::max({ scaleW, std::abs(wj), std::abs(wi) });
      if (!field.mu.empty())
      {
        lmu += l.weight * (field.mu[l.to] - field.mu[i]);
        scaleMu = std::max({ scaleMu, std::abs(field.mu[l.to]), std::abs(field.mu[i]) });
      }
    }
    worstW = std::max(worstW, std::abs(lw));
    worstMu = std::max(worstMu, std::abs(lmu));
  }
  // One scale for both parts: a field whose mu is rounding noise around 0 is not "rough".
  const double scale = std::max(scaleW, scaleMu);
  return scale > 0.0 ? std::max(worstW, worstMu) / scale : std::max(worstW, worstMu);
}

} // namespace tfd
