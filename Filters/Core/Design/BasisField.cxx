#include "BasisField.h"

#include "Dispatch.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <utility>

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

double Distance(const DesignElement& a, const DesignElement& b)
{
  return std::hypot(a.center[0] - b.center[0], a.center[1] - b.center[1]);
}

// ||A| - |B|| and |A| + |B| of a term: the least and the most |A zeta^N + B conj(zeta)^N| / r^N.
std::pair<double, double> Strength(const BasisTerm& t)
{
  const Complex p(t.pr, t.pi), q(t.qr, t.qi), i(0.0, 1.0);
  const double a = std::abs(0.5 * (p - i * q)), b = std::abs(0.5 * (p + i * q));
  return { std::abs(a - b), a + b };
}

// The largest r^N exp(-d r^2) for r in [lo, hi]: it rises up to r = sqrt(N / (2d)), then falls.
double PeakWeight(int n, double d, double lo, double hi)
{
  const double peak = d > 0.0 ? std::sqrt(n / (2.0 * d)) : hi;
  const double r = std::clamp(peak, lo, hi);
  return std::pow(r, n) * std::exp(-d * r * r);
}

BasisTerm Compile(const Design& design, const DesignElement& e, double tolerance)
{
  BasisTerm t = CompileTerm(e, EffectiveDecay(design, e), tolerance);
  t.x0 = e.center[0];
  t.y0 = e.center[1];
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

BasisTerm CompileTerm(const DesignElement& e, double decay, double tolerance)
{
  BasisTerm t;
  t.decay = decay;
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

double IsolationFactor::operator()(double zx, double zy) const
{
  const double t = (zx * zx + zy * zy) * this->inverseRadius2;
  double tp = t;
  for (int k = 1; k < this->power; ++k)
  {
    tp *= t;
  }
  return -std::expm1(-tp); // exactly 1 once tp > 37
}

BasisField::BasisField(const Design& design, double tolerance)
{
  const std::vector<DesignElement>& elements = design.elements;
  this->Terms_.reserve(elements.size());
  for (const DesignElement& e : elements)
  {
    this->Terms_.push_back(Compile(design, e, tolerance));
  }
  if (design.combine != Combination::Exact)
  {
    return;
  }
  // 2^-60: where exp(-t^p) is below it, 1 - exp(-t^p) rounds to 1.
  const double logOne = 60.0 * std::log(2.0);
  const std::size_t n = elements.size();
  std::vector<double> rho(n, 0.0);
  for (std::size_t j = 0; j < n; ++j)
  {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n; ++k)
    {
      const double d = Distance(elements[j], elements[k]);
      if (d > 0.0)
      {
        nearest = std::min(nearest, d);
      }
    }
    const double decay = this->Terms_[j].decay;
    rho[j] = std::min(0.5 * nearest, decay > 0.0 ? 1.0 / std::sqrt(decay) : nearest);
  }
  for (std::size_t j = 0; j < n; ++j)
  {
    if (!IsSingular(elements[j].type) || std::isinf(rho[j]) || std::isinf(1.0 / (rho[j] * rho[j])))
    {
      continue; // no other centre (or one too close to measure): nothing to keep away
    }
    const BasisTerm& own = this->Terms_[j];
    const double r = IsolationDisk * rho[j]; // the disk where j must be alone
    // Within the disk, every other term is at most `others`, and the other factors at least
    // `floor` (each is 1 - exp(-t^p) >= 1 - exp(-t) there, as t >= 1).
    double others = 0.0, floor = 1.0;
    for (std::size_t k = 0; k < n; ++k)
    {
      const double d = Distance(elements[j], elements[k]);
      if (k == j)
      {
        continue;
      }
      const BasisTerm& t = this->Terms_[k];
      others += Strength(t).second * PeakWeight(t.order, t.decay, std::max(0.0, d - r), d + r);
      if (IsSingular(elements[k].type) && !std::isinf(rho[k]))
      {
        floor *= -std::expm1(-std::pow(std::max(0.0, d - r) / rho[k], 2.0));
      }
    }
    // j's own pattern is at least (|A| - |B|) r^N exp(-d r^2) * floor on the disk's rim, and the
    // others times m_j at most others * (r / rho)^2p: the smallest p that keeps them below a
    // sixteenth of it leaves c_j the only zero in the disk, with a margin for the piecewise-linear
    // field (and the field smooth: p > N / 2 at least).
    const double mine = Strength(own).first * std::pow(r, own.order) *
      std::exp(-own.decay * r * r) * floor;
    int power = own.order / 2 + 1;
    if (others > 0.0 && mine > 0.0)
    {
      power = std::max(power, static_cast<int>(std::ceil(std::log(16.0 * others / mine) / (-2.0 * std::log(IsolationDisk)))));
    }
    IsolationFactor f;
    f.x0 = own.x0;
    f.y0 = own.y0;
    f.inverseRadius2 = 1.0 / (rho[j] * rho[j]);
    f.power = std::min(power, MaximumIsolationPower);
    f.cutoffRadius = rho[j] * std::pow(logOne, 0.5 / f.power);
    this->Terms_[j].factor = static_cast<int>(this->Factors_.size());
    this->Factors_.push_back(f);
  }
}

namespace
{
// The isolation factors whose box holds (x, y), ascending, as (factor, value) pairs.
void PointFactors(const std::vector<IsolationFactor>& factors, double x, double y,
  std::vector<std::pair<int, double>>& active)
{
  active.clear();
  for (std::size_t j = 0; j < factors.size(); ++j)
  {
    const IsolationFactor& f = factors[j];
    const double zx = x - f.x0;
    const double zy = y - f.y0;
    if (std::abs(zx) <= f.cutoffRadius && std::abs(zy) <= f.cutoffRadius)
    {
      active.emplace_back(static_cast<int>(j), f(zx, zy));
    }
  }
}

// The product of the active factors but `own`, in ascending order.
double OtherFactors(const std::vector<std::pair<int, double>>& active, int own)
{
  double product = 1.0;
  for (const std::pair<int, double>& f : active)
  {
    if (f.first != own)
    {
      product *= f.second;
    }
  }
  return product;
}

void EvaluateWith(const BasisField& field, double x, double y, double& u, double& v,
  std::vector<std::pair<int, double>>& active)
{
  u = 0.0;
  v = 0.0;
  PointFactors(field.Factors(), x, y, active);
  for (const BasisTerm& t : field.Terms())
  {
    const double zx = x - t.x0;
    const double zy = y - t.y0;
    if (std::abs(zx) > t.cutoffRadius || std::abs(zy) > t.cutoffRadius)
    {
      continue;
    }
    AccumulateTerm(t, zx, zy, active.empty() ? 1.0 : OtherFactors(active, t.factor), u, v);
  }
}
} // namespace

void AccumulateTerm(const BasisTerm& t, double zx, double zy, double weight, double& u, double& v)
{
  const double g = weight * std::exp(-t.decay * (zx * zx + zy * zy));
  double re, im;
  Power(zx, zy, t.order, re, im);
  u += g * (t.pr * re + t.qr * im);
  v += g * (t.pi * re + t.qi * im);
}

void BasisField::Evaluate(double x, double y, double& u, double& v) const
{
  std::vector<std::pair<int, double>> active;
  EvaluateWith(*this, x, y, u, v, active);
}

void BasisField::EvaluatePoints(
  const double* xy, std::size_t n, std::size_t stride, double* u, double* v) const
{
  std::vector<std::pair<int, double>> active;
  for (std::size_t k = 0; k < n; ++k)
  {
    EvaluateWith(*this, xy[k * stride], xy[k * stride + 1], u[k], v[k], active);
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
  // The columns within radius r of x0.
  auto columns = [&](double x0, double r) {
    if (std::isinf(r))
    {
      return Span{ 0, nx };
    }
    const double lo = std::ceil((x0 - r - grid.origin[0]) / sx);
    const double hi = std::floor((x0 + r - grid.origin[0]) / sx) + 1.0;
    return Span{ static_cast<int>(std::clamp(lo, 0.0, static_cast<double>(nx))),
      static_cast<int>(std::clamp(hi, 0.0, static_cast<double>(nx))) };
  };
  for (const IsolationFactor& f : field.Factors())
  {
    this->FactorSpans.push_back(columns(f.x0, f.cutoffRadius));
  }
  for (std::size_t k = 0; k < terms.size(); ++k)
  {
    const BasisTerm& t = terms[k];
    Span& s = this->Spans[k];
    s = columns(t.x0, t.cutoffRadius);
    double* row = this->ColumnWeights.data() + k * nx;
    for (int i = s.begin; i < s.end; ++i)
    {
      const double zx = grid.origin[0] + i * sx - t.x0;
      row[i] = std::exp(-t.decay * zx * zx);
    }
  }
}

void GridSampler::EvaluateFactors(double y, std::vector<double>& values,
  std::vector<double>& product, std::vector<Span>& spans, std::vector<int>& active) const
{
  const std::vector<IsolationFactor>& factors = this->Field.Factors();
  const Grid& grid = this->Grid_;
  const int nx = grid.size[0];
  std::fill(product.begin(), product.end(), 1.0);
  active.clear();
  for (std::size_t f = 0; f < factors.size(); ++f)
  {
    const IsolationFactor& m = factors[f];
    const double zy = y - m.y0;
    // The chord of the disk where the factor is below 1 (it is exactly 1 outside).
    const double chord = std::sqrt(std::max(0.0, m.cutoffRadius * m.cutoffRadius - zy * zy));
    Span& s = spans[f];
    s = this->FactorSpans[f];
    s.begin = std::max(s.begin,
      static_cast<int>(std::clamp(std::ceil((m.x0 - chord - grid.origin[0]) / grid.spacing[0]), 0.0,
        static_cast<double>(nx))));
    s.end = std::min(s.end,
      static_cast<int>(std::clamp(std::floor((m.x0 + chord - grid.origin[0]) / grid.spacing[0]) + 1.0,
        0.0, static_cast<double>(nx))));
    if (std::abs(zy) > m.cutoffRadius || s.begin >= s.end)
    {
      s = Span{};
      continue;
    }
    active.push_back(static_cast<int>(f));
    double* row = values.data() + f * static_cast<std::size_t>(nx);
    for (int i = s.begin; i < s.end; ++i)
    {
      row[i] = m(grid.origin[0] + i * grid.spacing[0] - m.x0, zy);
      product[i] *= row[i];
    }
  }
}

void GridSampler::EvaluateRows(int rowBegin, int rowEnd, double* u, double* v, int firstRow) const
{
  const std::vector<BasisTerm>& terms = this->Field.Terms();
  const Grid& grid = this->Grid_;
  const int nx = grid.size[0];
  const double sx = grid.spacing[0];
  // Exact designs: the isolation factors of the row and their product M. A term whose own
  // factor does not reach a point is multiplied there by M, as every other term: the row's
  // plain sum of those is scaled by M once. Within its own factor's span a term is multiplied
  // by the product of the others only, and added after the scaling.
  const bool exact = !this->Field.Factors().empty();
  std::vector<double> values(exact ? this->Field.Factors().size() * nx : 0);
  std::vector<double> product(exact ? nx : 0), weights(exact ? nx : 0);
  std::vector<Span> spans(this->Field.Factors().size()); // of the factors, on this row
  std::vector<int> active;
  auto own = [&](const BasisTerm& t) {
    return t.factor >= 0 && std::count(active.begin(), active.end(), t.factor)
      ? spans[t.factor]
      : Span{};
  };
  for (int j = rowBegin; j < rowEnd; ++j)
  {
    double* ur = u + static_cast<std::size_t>(j - firstRow) * nx;
    double* vr = v + static_cast<std::size_t>(j - firstRow) * nx;
    std::fill(ur, ur + nx, 0.0);
    std::fill(vr, vr + nx, 0.0);
    const double y = grid.origin[1] + j * grid.spacing[1];
    if (exact)
    {
      this->EvaluateFactors(y, values, product, spans, active);
    }
    // Adds term k over columns [begin, end) with weights ex (the row's column weights or others).
    auto accumulate = [&](std::size_t k, int begin, int end, const double* ex) {
      const BasisTerm& t = terms[k];
      const double zy = y - t.y0;
      const double ey = std::exp(-t.decay * zy * zy);
      const double zx0 = grid.origin[0] + begin * sx - t.x0;
      AccumulateRow(t, ex + begin, ey, zx0, sx, zy, end - begin, ur + begin, vr + begin);
    };
    auto reaches = [&](std::size_t k) {
      const Span& s = this->Spans[k];
      return std::abs(y - terms[k].y0) <= terms[k].cutoffRadius && s.begin < s.end;
    };
    for (std::size_t k = 0; k < terms.size(); ++k)
    {
      if (!reaches(k))
      {
        continue;
      }
      const Span& s = this->Spans[k];
      const double* ex = this->ColumnWeights.data() + k * nx;
      const Span mine = exact ? own(terms[k]) : Span{};
      if (mine.begin >= mine.end)
      {
        accumulate(k, s.begin, s.end, ex);
        continue;
      }
      accumulate(k, s.begin, std::max(s.begin, std::min(s.end, mine.begin)), ex);
      accumulate(k, std::min(s.end, std::max(s.begin, mine.end)), s.end, ex);
    }
    if (!exact || active.empty())
    {
      continue;
    }
    for (int i = 0; i < nx; ++i)
    {
      ur[i] *= product[i];
      vr[i] *= product[i];
    }
    for (std::size_t k = 0; k < terms.size(); ++k)
    {
      const Span mine = own(terms[k]);
      const Span& s = this->Spans[k];
      const int begin = std::max(s.begin, mine.begin), end = std::min(s.end, mine.end);
      if (begin >= end || !reaches(k))
      {
        continue;
      }
      const double* ex = this->ColumnWeights.data() + k * nx;
      for (int i = begin; i < end; ++i)
      {
        double others = 1.0;
        for (int f : active)
        {
          const Span& fs = spans[f];
          if (f != terms[k].factor && i >= fs.begin && i < fs.end)
          {
            others *= values[static_cast<std::size_t>(f) * nx + i];
          }
        }
        weights[i] = ex[i] * others;
      }
      accumulate(k, begin, end, weights.data());
    }
  }
}

} // namespace tfd
