#include "GridHarmonicFill.h"

#include "LargeBuffer.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>

namespace tfd
{

namespace
{
// Levels below this many unknowns are solved directly.
constexpr int CoarsestSize = 600;
constexpr int MaxLevels = 20;

int Slot(int dx, int dy)
{
  return (dy + 1) * 3 + (dx + 1);
}

// One level of the hierarchy: the operator A (diagonal plus off-diagonal rows), the grid
// position of each unknown, and the prolongation P from the next coarser level.
struct Level
{
  int nx = 0, ny = 0;
  LargeVector<int> index; ///< grid point -> unknown, -1 where the point is not one
  LargeVector<int> x, y;  ///< grid position of each unknown
  LargeVector<double> inverseDiagonal;
  LargeVector<double> diagonal;
  LargeVector<int> start, column; ///< off-diagonal rows of A
  LargeVector<int> lowerEnd;      ///< per row, the end of its entries for earlier unknowns
  LargeVector<double> value;
  LargeVector<int> pStart, pColumn; ///< rows of P: fine unknown -> coarse unknowns
  LargeVector<double> pValue;
  LargeVector<double> b, v; ///< scratch below the top level: right-hand side, solution (K each)

  int Size() const { return static_cast<int>(this->x.size()); }
};

// Off-diagonal entries by neighbour offset, before they become rows.
using SlotRow = std::array<double, 9>;

void SetRows(Level& level, const LargeVector<SlotRow>& off)
{
  const int n = level.Size();
  level.start.assign(static_cast<std::size_t>(n) + 1, 0);
  level.lowerEnd.resize(static_cast<std::size_t>(n));
  level.column.clear();
  level.value.clear();
  level.column.reserve(static_cast<std::size_t>(n) * 8);
  level.value.reserve(static_cast<std::size_t>(n) * 8);
  for (int u = 0; u < n; ++u)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        if (dx == 0 && dy == 0)
        {
          // Slots are visited in grid order: those before (0, 0) hold the earlier unknowns.
          level.lowerEnd[u] = static_cast<int>(level.column.size());
          continue;
        }
        const double a = off[u][Slot(dx, dy)];
        if (a == 0.0)
        {
          continue;
        }
        const int nx = level.x[u] + dx, ny = level.y[u] + dy;
        level.column.push_back(level.index[static_cast<std::size_t>(ny) * level.nx + nx]);
        level.value.push_back(a);
      }
    }
    level.start[u + 1] = static_cast<int>(level.column.size());
  }
  level.inverseDiagonal.resize(n);
  for (int u = 0; u < n; ++u)
  {
    level.inverseDiagonal[u] = 1.0 / level.diagonal[u];
  }
}

// The coarse level under `fine`, with fine.P and the Galerkin operator P^T A P. `coarse` may hold
// an earlier level: its arrays are reused, so repeated fills of similar regions touch no fresh
// memory.
void Coarsen(Level& fine, Level& coarse, LargeVector<SlotRow>& off)
{
  coarse.x.clear();
  coarse.y.clear();
  coarse.nx = (fine.nx + 1) / 2;
  coarse.ny = (fine.ny + 1) / 2;
  coarse.index.assign(static_cast<std::size_t>(coarse.nx) * coarse.ny, -1);
  for (int u = 0; u < fine.Size(); ++u)
  {
    if (fine.x[u] % 2 == 0 && fine.y[u] % 2 == 0)
    {
      coarse.index[static_cast<std::size_t>(fine.y[u] / 2) * coarse.nx + fine.x[u] / 2] =
        coarse.Size();
      coarse.x.push_back(fine.x[u] / 2);
      coarse.y.push_back(fine.y[u] / 2);
    }
  }
  // Bilinear prolongation: a fine point takes the coarse points around it that exist.
  fine.pStart.assign(static_cast<std::size_t>(fine.Size()) + 1, 0);
  fine.pColumn.clear();
  fine.pValue.clear();
  for (int u = 0; u < fine.Size(); ++u)
  {
    const int fx = fine.x[u], fy = fine.y[u];
    const int x0 = fx / 2, x1 = (fx + 1) / 2, y0 = fy / 2, y1 = (fy + 1) / 2;
    const double wx = x0 == x1 ? 1.0 : 0.5, wy = y0 == y1 ? 1.0 : 0.5;
    for (int cy = y0; cy <= y1; ++cy)
    {
      for (int cx = x0; cx <= x1; ++cx)
      {
        if (cx >= coarse.nx || cy >= coarse.ny)
        {
          continue;
        }
        const int c = coarse.index[static_cast<std::size_t>(cy) * coarse.nx + cx];
        if (c >= 0)
        {
          fine.pColumn.push_back(c);
          fine.pValue.push_back(wx * wy);
        }
      }
    }
    fine.pStart[u + 1] = static_cast<int>(fine.pColumn.size());
  }
  // Galerkin: (P^T A P)_IJ = sum over fine r, s of P_rI A_rs P_sJ; coarse neighbours are within
  // one step, as fine ones are.
  const int nc = coarse.Size();
  off.assign(static_cast<std::size_t>(nc), SlotRow{});
  coarse.diagonal.assign(static_cast<std::size_t>(nc), 0.0);
  auto add = [&](int i, int j, double a) {
    if (i == j)
    {
      coarse.diagonal[i] += a;
    }
    else
    {
      off[i][Slot(coarse.x[j] - coarse.x[i], coarse.y[j] - coarse.y[i])] += a;
    }
  };
  for (int r = 0; r < fine.Size(); ++r)
  {
    for (int pr = fine.pStart[r]; pr < fine.pStart[r + 1]; ++pr)
    {
      const int i = fine.pColumn[pr];
      const double p = fine.pValue[pr];
      for (int ps = fine.pStart[r]; ps < fine.pStart[r + 1]; ++ps)
      {
        add(i, fine.pColumn[ps], p * fine.diagonal[r] * fine.pValue[ps]);
      }
      for (int e = fine.start[r]; e < fine.start[r + 1]; ++e)
      {
        const int s = fine.column[e];
        const double pa = p * fine.value[e];
        for (int ps = fine.pStart[s]; ps < fine.pStart[s + 1]; ++ps)
        {
          add(i, fine.pColumn[ps], pa * fine.pValue[ps]);
        }
      }
    }
  }
  SetRows(coarse, off);
}

// Everything a fill allocates, kept per thread between fills.
struct Workspace
{
  LargeVector<Level> levels;
  std::size_t used = 0; ///< levels in use by the current fill
  LargeVector<SlotRow> off;
  LargeVector<double> b, x, r, z, p, q;
  std::vector<LargeVector<double>> solutions;
};

template <int K>
class Solver
{
public:
  explicit Solver(Workspace& work)
    : Levels(work.levels)
    , Used(static_cast<int>(work.used))
  {
    const Level& last = this->Levels[this->Used - 1];
    const Eigen::Index n = last.Size();
    std::vector<Eigen::Triplet<double>> entries;
    for (int u = 0; u < last.Size(); ++u)
    {
      entries.emplace_back(u, u, last.diagonal[u]);
      for (int e = last.start[u]; e < last.start[u + 1]; ++e)
      {
        entries.emplace_back(u, last.column[e], last.value[e]);
      }
    }
    Eigen::SparseMatrix<double> a(n, n);
    a.setFromTriplets(entries.begin(), entries.end());
    this->Coarsest.compute(a);
    for (int l = 1; l < this->Used; ++l)
    {
      Level& level = this->Levels[l];
      const std::size_t size = static_cast<std::size_t>(level.Size()) * K;
      level.b.resize(size);
      level.v.resize(size);
    }
  }

  bool Factored() const { return this->Coarsest.info() == Eigen::Success; }

  /// out = A in on level l.
  void Apply(int l, const double* in, double* out) const
  {
    const Level& level = this->Levels[l];
    for (int u = 0; u < level.Size(); ++u)
    {
      double sum[K];
      for (int k = 0; k < K; ++k)
      {
        sum[k] = level.diagonal[u] * in[u * K + k];
      }
      for (int e = level.start[u]; e < level.start[u + 1]; ++e)
      {
        const double a = level.value[e];
        const double* other = in + static_cast<std::size_t>(level.column[e]) * K;
        for (int k = 0; k < K; ++k)
        {
          sum[k] += a * other[k];
        }
      }
      for (int k = 0; k < K; ++k)
      {
        out[u * K + k] = sum[k];
      }
    }
  }

  /// z = M^-1 r: one symmetric V-cycle from zero.
  void Precondition(const double* r, double* z) { this->Cycle(0, r, z); }

private:
  // One V-cycle for A v = b from v = 0 on level l: forward Gauss-Seidel, coarse correction,
  // backward Gauss-Seidel.
  void Cycle(int l, const double* b, double* v)
  {
    Level& level = this->Levels[l];
    const int n = level.Size();
    if (l + 1 == this->Used)
    {
      using Rows = Eigen::Matrix<double, Eigen::Dynamic, K, K == 1 ? Eigen::ColMajor : Eigen::RowMajor>;
      Eigen::Map<Rows>(v, n, K) = this->Coarsest.solve(
        Eigen::Matrix<double, Eigen::Dynamic, K>(Eigen::Map<const Rows>(b, n, K)));
      return;
    }
    const int* start = level.start.data();
    const int* mid = level.lowerEnd.data();
    const int* column = level.column.data();
    const double* value = level.value.data();
    const double* inverse = level.inverseDiagonal.data();
    // Forward sweep from zero: only the neighbours before u (rows are in grid order) hold values.
    for (int u = 0; u < n; ++u)
    {
      double sum[K];
      for (int k = 0; k < K; ++k)
      {
        sum[k] = b[u * K + k];
      }
      for (int e = start[u]; e < mid[u]; ++e)
      {
        const double* other = v + static_cast<std::size_t>(column[e]) * K;
        for (int k = 0; k < K; ++k)
        {
          sum[k] -= value[e] * other[k];
        }
      }
      for (int k = 0; k < K; ++k)
      {
        v[u * K + k] = sum[k] * inverse[u];
      }
    }
    // After that sweep each row's residual is what its later neighbours owe:
    // r_u = -sum over s after u of A_us v_s. Restrict it straight away: b_c = P^T r.
    Level& coarse = this->Levels[l + 1];
    double* coarseB = coarse.b.data();
    double* coarseV = coarse.v.data();
    std::fill(coarse.b.begin(), coarse.b.end(), 0.0);
    for (int u = 0; u < n; ++u)
    {
      double r[K] = {};
      for (int e = mid[u]; e < start[u + 1]; ++e)
      {
        const double* other = v + static_cast<std::size_t>(column[e]) * K;
        for (int k = 0; k < K; ++k)
        {
          r[k] -= value[e] * other[k];
        }
      }
      for (int e = level.pStart[u]; e < level.pStart[u + 1]; ++e)
      {
        double* target = coarseB + static_cast<std::size_t>(level.pColumn[e]) * K;
        for (int k = 0; k < K; ++k)
        {
          target[k] += level.pValue[e] * r[k];
        }
      }
    }
    this->Cycle(l + 1, coarseB, coarseV);
    for (int u = 0; u < n; ++u)
    {
      for (int e = level.pStart[u]; e < level.pStart[u + 1]; ++e)
      {
        const double* source = coarseV + static_cast<std::size_t>(level.pColumn[e]) * K;
        for (int k = 0; k < K; ++k)
        {
          v[u * K + k] += level.pValue[e] * source[k];
        }
      }
    }
    for (int u = n - 1; u >= 0; --u)
    {
      double sum[K];
      for (int k = 0; k < K; ++k)
      {
        sum[k] = b[u * K + k];
      }
      for (int e = start[u]; e < start[u + 1]; ++e)
      {
        const double* other = v + static_cast<std::size_t>(column[e]) * K;
        for (int k = 0; k < K; ++k)
        {
          sum[k] -= value[e] * other[k];
        }
      }
      for (int k = 0; k < K; ++k)
      {
        v[u * K + k] = sum[k] * inverse[u];
      }
    }
  }

  LargeVector<Level>& Levels;
  int Used;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> Coarsest;
};

// Per field, the dot product of a and b (K interleaved fields) in one pass.
template <int K>
void Dots(const LargeVector<double>& a, const LargeVector<double>& b, double (&out)[K])
{
  double sum[K] = {};
  for (std::size_t i = 0; i < a.size(); i += K)
  {
    for (int k = 0; k < K; ++k)
    {
      sum[k] += a[i + k] * b[i + k];
    }
  }
  std::copy(sum, sum + K, out);
}

// Conjugate gradients for K fields at once, each with its own step lengths.
template <int K>
std::string Fill(Workspace& work, const GridRegionStencil& stencil,
  const std::vector<double*>& fields, const GridHarmonicOptions& options,
  LargeVector<double>* solutions)
{
  Solver<K> solver(work);
  if (!solver.Factored())
  {
    return "the coarsest multigrid level could not be factored";
  }
  const Level& top = work.levels[0];
  const int n = top.Size();
  const std::size_t size = static_cast<std::size_t>(n) * K;
  LargeVector<double>&b = work.b, &x = work.x, &r = work.r, &z = work.z, &p = work.p, &q = work.q;
  b.assign(size, 0.0);
  for (auto* v : { &x, &r, &z, &p, &q })
  {
    v->resize(size);
  }
  double limit[K];
  for (int k = 0; k < K; ++k)
  {
    double scale = 0.0;
    const double* f = fields[k];
    for (int u = 0; u < n; ++u)
    {
      const std::int64_t point = stencil.points[u];
      x[u * K + k] = f[point];
      scale = std::max(scale, std::abs(f[point]));
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          const double w = stencil.weights[u][Slot(dx, dy)];
          if (w == 0.0 || (dx == 0 && dy == 0) ||
            top.index[static_cast<std::size_t>(top.y[u] + dy) * top.nx + top.x[u] + dx] >= 0)
          {
            continue;
          }
          const double value = f[point + static_cast<std::int64_t>(dy) * stencil.nx + dx];
          b[u * K + k] += w * value;
          scale = std::max(scale, std::abs(value));
        }
      }
    }
    if (!std::isfinite(scale))
    {
      return "the field holds values that are not finite numbers";
    }
    limit[k] = options.tolerance * scale;
  }

  bool active[K];
  double rz[K];
  auto residual = [&]() {
    solver.Apply(0, x.data(), r.data());
    for (std::size_t i = 0; i < size; ++i)
    {
      r[i] = b[i] - r[i];
    }
  };
  auto converged = [&]() {
    double worst[K] = {};
    for (std::size_t i = 0; i < size; i += K)
    {
      for (int k = 0; k < K; ++k)
      {
        worst[k] = std::max(worst[k], std::abs(r[i + k]));
      }
    }
    bool all = true;
    for (int k = 0; k < K; ++k)
    {
      active[k] = worst[k] > limit[k];
      all = all && !active[k];
    }
    return all;
  };
  auto restart = [&]() {
    solver.Precondition(r.data(), z.data());
    p = z;
    Dots<K>(r, z, rz);
  };

  residual();
  bool done = converged();
  if (!done)
  {
    restart();
  }
  for (int iteration = 0; !done && iteration < options.maxIterations; ++iteration)
  {
    solver.Apply(0, p.data(), q.data());
    double alpha[K], pq[K];
    Dots<K>(p, q, pq);
    for (int k = 0; k < K; ++k)
    {
      alpha[k] = active[k] && pq[k] > 0.0 ? rz[k] / pq[k] : 0.0;
    }
    for (int u = 0; u < n; ++u)
    {
      for (int k = 0; k < K; ++k)
      {
        x[u * K + k] += alpha[k] * p[u * K + k];
        r[u * K + k] -= alpha[k] * q[u * K + k];
      }
    }
    if (converged())
    {
      // The recurred residual drifts from the true one; accept only what the true one says.
      residual();
      done = converged();
      if (!done)
      {
        restart();
      }
      continue;
    }
    solver.Precondition(r.data(), z.data());
    double beta[K], next[K];
    Dots<K>(r, z, next);
    for (int k = 0; k < K; ++k)
    {
      beta[k] = active[k] && rz[k] != 0.0 ? next[k] / rz[k] : 0.0;
      rz[k] = next[k];
    }
    for (int u = 0; u < n; ++u)
    {
      for (int k = 0; k < K; ++k)
      {
        p[u * K + k] = active[k] ? z[u * K + k] + beta[k] * p[u * K + k] : 0.0;
      }
    }
  }
  if (!done)
  {
    return "the harmonic fill did not converge";
  }
  for (int k = 0; k < K; ++k)
  {
    LargeVector<double>& solution = solutions[k];
    solution.resize(static_cast<std::size_t>(n));
    for (int u = 0; u < n; ++u)
    {
      solution[u] = x[u * K + k];
    }
  }
  return {};
}
} // namespace

std::string FillGridHarmonic(const GridRegionStencil& stencil, const std::vector<double*>& fields,
  const GridHarmonicOptions& options)
{
  if (stencil.points.empty() || fields.empty())
  {
    return {};
  }
  static thread_local Workspace work;
  if (work.levels.empty())
  {
    work.levels.resize(1);
  }
  work.used = 1;
  Level& top = work.levels[0];
  top.nx = stencil.nx;
  top.ny = stencil.ny;
  top.index.assign(static_cast<std::size_t>(stencil.nx) * stencil.ny, -1);
  const int n = static_cast<int>(stencil.points.size());
  top.x.resize(n);
  top.y.resize(n);
  for (int u = 0; u < n; ++u)
  {
    const std::int64_t point = stencil.points[u];
    top.index[static_cast<std::size_t>(point)] = u;
    top.x[u] = static_cast<int>(point % stencil.nx);
    top.y[u] = static_cast<int>(point / stencil.nx);
  }
  // A = diagonal sum of the weights, minus the weights to neighbours that are unknowns too.
  LargeVector<SlotRow>& off = work.off;
  off.assign(static_cast<std::size_t>(n), SlotRow{});
  top.diagonal.assign(static_cast<std::size_t>(n), 0.0);
  bool anchored = false;
  for (int u = 0; u < n; ++u)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        const double w = stencil.weights[u][Slot(dx, dy)];
        if (w == 0.0 || (dx == 0 && dy == 0))
        {
          continue;
        }
        top.diagonal[u] += w;
        const int gx = top.x[u] + dx, gy = top.y[u] + dy;
        if (top.index[static_cast<std::size_t>(gy) * top.nx + gx] >= 0)
        {
          off[u][Slot(dx, dy)] = -w;
        }
        else
        {
          anchored = anchored || w > 0.0;
        }
      }
    }
    if (!(top.diagonal[u] > 0.0))
    {
      return "a region point has no edge with a positive weight";
    }
  }
  if (!anchored)
  {
    return "the region covers the whole field, so nothing outside it holds its values";
  }
  SetRows(top, off);
  while (work.levels[work.used - 1].Size() > CoarsestSize && work.used < MaxLevels)
  {
    if (work.levels.size() == work.used)
    {
      work.levels.emplace_back();
    }
    Coarsen(work.levels[work.used - 1], work.levels[work.used], work.off);
    if (work.levels[work.used].Size() == 0)
    {
      break;
    }
    ++work.used;
  }

  // Up to three fields share each pass over the stencil.
  std::vector<LargeVector<double>>& solutions = work.solutions;
  if (solutions.size() < fields.size())
  {
    solutions.resize(fields.size());
  }
  for (std::size_t first = 0; first < fields.size(); first += 3)
  {
    const std::vector<double*> group(
      fields.begin() + first, fields.begin() + std::min(fields.size(), first + 3));
    std::string why;
    switch (group.size())
    {
      case 1:
        why = Fill<1>(work, stencil, group, options, solutions.data() + first);
        break;
      case 2:
        why = Fill<2>(work, stencil, group, options, solutions.data() + first);
        break;
      default:
        why = Fill<3>(work, stencil, group, options, solutions.data() + first);
        break;
    }
    if (!why.empty())
    {
      return why;
    }
  }
  for (std::size_t k = 0; k < fields.size(); ++k)
  {
    for (int u = 0; u < n; ++u)
    {
      fields[k][stencil.points[u]] = solutions[k][u];
    }
  }
  return {};
}

} // namespace tfd
