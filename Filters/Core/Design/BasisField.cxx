#include "BasisField.h"

#include "Dispatch.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace tfd
{

namespace
{

using Complex = std::complex<double>;

// The radius beyond which C r^N exp(-d r^2) <= tol for every r (see BasisField.h). The function
// decreases for r >= sqrt(N / (2d)), so bisect on its logarithm from there.
double CutoffRadius(double c, int n, double d, double tol)
{
  if (d <= 0.0)
  {
    return std::numeric_limits<double>::infinity();
  }
  if (c <= 0.0)
  {
    return 0.0;
  }
  tol = std::max(tol, 1e-300);
  const double logTarget = std::log(tol / c);
  auto excess = [&](double r) { return (n > 0 ? n * std::log(r) : 0.0) - d * r * r - logTarget; };
  double lo = n > 0 ? std::sqrt(n / (2.0 * d)) : 0.0;
  if (excess(std::max(lo, 1e-300)) <= 0.0)
  {
    return lo;
  }
  double hi = std::max(1.0, 2.0 * lo);
  while (excess(hi) > 0.0)
  {
    hi *= 2.0;
  }
  for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it)
  {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) > 0.0 ? lo : hi) = mid;
  }
  return hi;
}

BasisTerm Compile(const Design& design, const DesignElement& e, double tolerance)
{
  BasisTerm t;
  t.x0 = e.center[0];
  t.y0 = e.center[1];
  t.decay = EffectiveDecay(design, e);
  Complex a, b;
  if (e.type == ElementType::Regular)
  {
    // Eq. (5): theta0 = 2 atan(VY / VX), rho0 the magnitude; the rotation turns it by 2r.
    const double theta0 = 2.0 * std::atan2(e.direction[1], e.direction[0]);
    a = e.scale * e.magnitude * std::polar(1.0, theta0 + 2.0 * e.rotation);
    b = 0.0;
    t.order = 0;
  }
  else
  {
    std::array<double, 4> m{};
    OrderForm(e, t.order, m);
    // The real-linear map (x, y) -> (ax + by, cx + dy) is z -> alpha z + beta conj(z).
    const Complex alpha(0.5 * (m[0] + m[3]), 0.5 * (m[2] - m[1]));
    const Complex beta(0.5 * (m[0] - m[3]), 0.5 * (m[2] + m[1]));
    // T'(p) = R_r T(R_r^-1 zeta) R_r^T then R_t . R_t^T: zeta -> e^{-ir} zeta inside, and the
    // value times e^{2i(r + t)}.
    const int n = t.order;
    const double r = e.rotation;
    const double tw = e.twist;
    a = e.scale * alpha * std::polar(1.0, (2.0 - n) * r + 2.0 * tw);
    b = e.scale * beta * std::polar(1.0, (2.0 + n) * r + 2.0 * tw);
  }
  const Complex p = a + b;
  const Complex q = Complex(0.0, 1.0) * (a - b);
  t.pr = p.real();
  t.pi = p.imag();
  t.qr = q.real();
  t.qi = q.imag();
  t.cutoffRadius = CutoffRadius(std::abs(a) + std::abs(b), t.order, t.decay, tolerance);
  return t;
}

// zeta^N by repeated multiplication (N <= MaximumOrder): vectorizes across a row.
inline void Power(double zx, double zy, int n, double& pr, double& pi)
{
  pr = 1.0;
  pi = 0.0;
  for (int k = 0; k < n; ++k)
  {
    const double r = pr * zx - pi * zy;
    pi = pr * zy + pi * zx;
    pr = r;
  }
}

// Adds one term to a run of points on one row: u[i] += g_i (P Re zeta_i^N + Q Im zeta_i^N).
// The hot loop of field evaluation: also built for x86-64-v3 (simd/Dispatch.h).
TFD_SIMD_INLINE void AccumulateRowBody(const BasisTerm& t, const double* ex, double ey,
  double zx0, double sx, double zy, int count, double* __restrict u, double* __restrict v)
{
  const double pr = t.pr, pim = t.pi, qr = t.qr, qi = t.qi;
  switch (t.order)
  {
    case 0:
      for (int i = 0; i < count; ++i)
      {
        const double g = ex[i] * ey;
        u[i] += g * pr;
        v[i] += g * pim;
      }
      return;
    case 1:
      for (int i = 0; i < count; ++i)
      {
        const double g = ex[i] * ey;
        const double zx = zx0 + i * sx;
        u[i] += g * (pr * zx + qr * zy);
        v[i] += g * (pim * zx + qi * zy);
      }
      return;
    case 2:
      for (int i = 0; i < count; ++i)
      {
        const double g = ex[i] * ey;
        const double zx = zx0 + i * sx;
        const double re = zx * zx - zy * zy;
        const double im = 2.0 * zx * zy;
        u[i] += g * (pr * re + qr * im);
        v[i] += g * (pim * re + qi * im);
      }
      return;
    default:
      for (int i = 0; i < count; ++i)
      {
        const double g = ex[i] * ey;
        double re, im;
        Power(zx0 + i * sx, zy, t.order, re, im);
        u[i] += g * (pr * re + qr * im);
        v[i] += g * (pim * re + qi * im);
      }
      return;
  }
}

void AccumulateRowBaseline(const BasisTerm& t, const double* ex, double ey, double zx0,
  double sx, double zy, int count, double* __restrict u, double* __restrict v)
{
  AccumulateRowBody(t, ex, ey, zx0, sx, zy, count, u, v);
}

#if TFD_SIMD_HAVE_V3
TFD_SIMD_V3 void AccumulateRowV3(const BasisTerm& t, const double* ex, double ey, double zx0,
  double sx, double zy, int count, double* __restrict u, double* __restrict v)
{
  AccumulateRowBody(t, ex, ey, zx0, sx, zy, count, u, v);
}
#endif

void AccumulateRow(const BasisTerm& t, const double* ex, double ey, double zx0, double sx,
  double zy, int count, double* __restrict u, double* __restrict v)
{
#if TFD_SIMD_HAVE_V3
  if (simd::UseV3())
  {
    AccumulateRowV3(t, ex, ey, zx0, sx, zy, count, u, v);
    return;
  }
#endif
  AccumulateRowBaseline(t, ex, ey, zx0, sx, zy, count, u, v);
}

} // namespace

Grid DomainGrid(const Domain& domain)
{
  Grid g;
  const auto& b = domain.bounds;
  g.origin[0] = b[0];
  g.origin[1] = b[2];
  g.size[0] = domain.resolution[0];
  g.size[1] = domain.resolution[1];
  g.spacing[0] = (b[1] - b[0]) / (g.size[0] - 1);
  g.spacing[1] = (b[3] - b[2]) / (g.size[1] - 1);
  return g;
}

BasisField::BasisField(const Design& design, double tolerance)
{
  this->Terms_.reserve(design.elements.size());
  for (const DesignElement& e : design.elements)
  {
    this->Terms_.push_back(Compile(design, e, tolerance));
  }
}

void BasisField::Evaluate(double x, double y, double& u, double& v) const
{
  u = 0.0;
  v = 0.0;
  for (const BasisTerm& t : this->Terms_)
  {
    const double zx = x - t.x0;
    const double zy = y - t.y0;
    if (std::abs(zx) > t.cutoffRadius || std::abs(zy) > t.cutoffRadius)
    {
      continue;
    }
    const double g = std::exp(-t.decay * (zx * zx + zy * zy));
    double re, im;
    Power(zx, zy, t.order, re, im);
    u += g * (t.pr * re + t.qr * im);
    v += g * (t.pi * re + t.qi * im);
  }
}

void BasisField::EvaluatePoints(
  const double* xy, std::size_t n, std::size_t stride, double* u, double* v) const
{
  for (std::size_t k = 0; k < n; ++k)
  {
    this->Evaluate(xy[k * stride], xy[k * stride + 1], u[k], v[k]);
  }
}

void BasisField::EvaluateGrid(const Grid& grid, double* u, double* v) const
{
  GridSampler(*this, grid).EvaluateRows(0, grid.size[1], u, v);
}

GridSampler::GridSampler(const BasisField& field, const Grid& grid)
  : Field(field)
  , Grid_(grid)
{
  const std::vector<BasisTerm>& terms = field.Terms();
  const int nx = grid.size[0];
  const double sx = grid.spacing[0];
  this->Spans.resize(terms.size());
  this->ColumnWeights.resize(terms.size() * static_cast<std::size_t>(nx));
  for (std::size_t k = 0; k < terms.size(); ++k)
  {
    const BasisTerm& t = terms[k];
    Span& s = this->Spans[k];
    if (std::isinf(t.cutoffRadius))
    {
      s = { 0, nx };
    }
    else
    {
      const double lo = std::ceil((t.x0 - t.cutoffRadius - grid.origin[0]) / sx);
      const double hi = std::floor((t.x0 + t.cutoffRadius - grid.origin[0]) / sx) + 1.0;
      s.begin = static_cast<int>(std::clamp(lo, 0.0, static_cast<double>(nx)));
      s.end = static_cast<int>(std::clamp(hi, 0.0, static_cast<double>(nx)));
    }
    double* row = this->ColumnWeights.data() + k * nx;
    for (int i = s.begin; i < s.end; ++i)
    {
      const double zx = grid.origin[0] + i * sx - t.x0;
      row[i] = std::exp(-t.decay * zx * zx);
    }
  }
}

void GridSampler::EvaluateRows(int rowBegin, int rowEnd, double* u, double* v) const
{
  const std::vector<BasisTerm>& terms = this->Field.Terms();
  const Grid& grid = this->Grid_;
  const int nx = grid.size[0];
  const double sx = grid.spacing[0];
  for (int j = rowBegin; j < rowEnd; ++j)
  {
    double* ur = u + static_cast<std::size_t>(j) * nx;
    double* vr = v + static_cast<std::size_t>(j) * nx;
    std::fill(ur, ur + nx, 0.0);
    std::fill(vr, vr + nx, 0.0);
    const double y = grid.origin[1] + j * grid.spacing[1];
    for (std::size_t k = 0; k < terms.size(); ++k)
    {
      const BasisTerm& t = terms[k];
      const Span& s = this->Spans[k];
      const double zy = y - t.y0;
      if (std::abs(zy) > t.cutoffRadius || s.begin >= s.end)
      {
        continue;
      }
      const double ey = std::exp(-t.decay * zy * zy);
      const double zx0 = grid.origin[0] + s.begin * sx - t.x0;
      AccumulateRow(t, this->ColumnWeights.data() + k * nx + s.begin, ey, zx0, sx, zy,
        s.end - s.begin, ur + s.begin, vr + s.begin);
    }
  }
}

} // namespace tfd
