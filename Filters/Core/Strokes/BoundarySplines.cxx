#include "BoundarySplines.h"

#include "Error.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <unordered_map>

namespace tfd
{

namespace
{
// Directions in the pixel frame (y down): east, south, west, north.
constexpr int DX[4] = { 1, 0, -1, 0 };
constexpr int DY[4] = { 0, 1, 0, -1 };

// The pixel left and right of the crack that leaves corner (cx, cy) in direction d; corner
// (cx, cy) is the top-left corner of pixel (cx, cy).
void Sides(int cx, int cy, int d, int left[2], int right[2])
{
  static constexpr int L[4][2] = { { 0, -1 }, { 0, 0 }, { -1, 0 }, { -1, -1 } };
  static constexpr int R[4][2] = { { 0, 0 }, { -1, 0 }, { -1, -1 }, { 0, -1 } };
  left[0] = cx + L[d][0];
  left[1] = cy + L[d][1];
  right[0] = cx + R[d][0];
  right[1] = cy + R[d][1];
}

int LabelAt(const Raster<int>& r, const int p[2])
{
  return p[0] >= 0 && p[1] >= 0 && p[0] < r.width && p[1] < r.height ? r(p[0], p[1]) : 0;
}

// One number per crack of the image, the same whichever region traces it.
long long CrackKey(int cx, int cy, int d, int width)
{
  const bool horizontal = d == 0 || d == 2;
  const int x = d == 2 ? cx - 1 : cx;
  const int y = d == 3 ? cy - 1 : cy;
  return (static_cast<long long>(y) * (width + 2) + x) * 2 + (horizontal ? 0 : 1);
}

int Wrap(long long i, int n)
{
  return static_cast<int>(((i % n) + n) % n);
}

struct Traced
{
  RegionBoundary boundary;
  std::vector<long long> cracks;
  std::unordered_map<long long, int> indexOfCrack;
  std::vector<double> sharpness;
  std::vector<bool> key, sharp, locked;
};

RegionBoundary Trace(const Raster<int>& regions, int label, std::vector<long long>* cracks)
{
  RegionBoundary b;
  b.region = label;
  int x0 = -1, y0 = -1;
  for (int y = 0; y < regions.height && x0 < 0; ++y)
  {
    for (int x = 0; x < regions.width; ++x)
    {
      if (regions(x, y) == label)
      {
        x0 = x;
        y0 = y;
        break;
      }
    }
  }
  if (x0 < 0)
  {
    return b;
  }
  // Region on the right, 4-connected: turn right where the pixel ahead-right is outside, go
  // straight where only it is inside, turn left where both ahead are inside.
  int cx = x0, cy = y0, d = 0;
  do
  {
    int left[2], right[2];
    Sides(cx, cy, d, left, right);
    const bool r = LabelAt(regions, right) == label;
    const bool l = LabelAt(regions, left) == label;
    if (!r)
    {
      d = (d + 1) % 4;
    }
    else if (l)
    {
      d = (d + 3) % 4;
    }
    if (b.points.empty())
    {
      d = 0; // the top edge of the first pixel
    }
    Sides(cx, cy, d, left, right);
    b.points.push_back({ cx - 0.5 + 0.5 * DX[d], cy - 0.5 + 0.5 * DY[d] });
    b.outsideRegions.push_back(LabelAt(regions, left));
    if (cracks)
    {
      cracks->push_back(CrackKey(cx, cy, d, regions.width));
    }
    cx += DX[d];
    cy += DY[d];
    // The next crack to emit leaves (cx, cy); the loop closes when it is the first one again.
    int nl[2], nr[2];
    Sides(cx, cy, d, nl, nr);
    const bool nextRight = LabelAt(regions, nr) == label;
    const bool nextLeft = LabelAt(regions, nl) == label;
    const int nd = !nextRight ? (d + 1) % 4 : (nextLeft ? (d + 3) % 4 : d);
    if (cx == x0 && cy == y0 && nd == 0)
    {
      break;
    }
  } while (b.points.size() < 4 * regions.data.size() + 4);
  return b;
}

double Dist(const PixelPoint& a, const PixelPoint& b)
{
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

// Adds evenly spaced key points to every gap between adjacent key points longer than spacing.
void FillGaps(std::vector<bool>& key, int spacing)
{
  const int n = static_cast<int>(key.size());
  std::vector<int> keys;
  for (int i = 0; i < n; ++i)
  {
    if (key[i])
    {
      keys.push_back(i);
    }
  }
  if (keys.empty())
  {
    const int count = std::max(3, (n + spacing - 1) / spacing);
    for (int k = 0; k < std::min(count, n); ++k)
    {
      key[static_cast<std::size_t>(std::lround(static_cast<double>(k) * n / count)) % n] = true;
    }
    return;
  }
  for (std::size_t k = 0; k < keys.size(); ++k)
  {
    const int a = keys[k];
    const int gap = keys.size() == 1 ? n : Wrap(keys[(k + 1) % keys.size()] - a, n);
    const int pieces = std::max(keys.size() == 1 ? 3 : 1, (gap + spacing - 1) / spacing);
    for (int p = 1; p < pieces; ++p)
    {
      key[Wrap(a + std::lround(static_cast<double>(p) * gap / pieces), n)] = true;
    }
  }
}

std::vector<bool> SharpMaxima(const std::vector<double>& s, const BoundarySplineOptions& options)
{
  const int n = static_cast<int>(s.size());
  std::vector<bool> sharp(s.size(), false);
  const int window = std::min(options.maximumWindow, (n - 1) / 2);
  for (int i = 0; i < n; ++i)
  {
    if (s[i] < options.sharpnessThreshold)
    {
      continue;
    }
    bool best = true;
    for (int k = 1; k <= window && best; ++k)
    {
      // Strictly sharper than what comes before, at least as sharp as what follows: one point
      // per plateau.
      best = s[i] > s[Wrap(i - k, n)] && s[i] >= s[Wrap(i + k, n)];
    }
    sharp[i] = best;
  }
  return sharp;
}
} // namespace

RegionBoundary TraceBoundary(const Raster<int>& regions, int label)
{
  return Trace(regions, label, nullptr);
}

std::vector<double> Sharpness(const std::vector<PixelPoint>& points, int offset)
{
  const int n = static_cast<int>(points.size());
  std::vector<double> s(points.size(), -1.0);
  for (int i = 0; i < n; ++i)
  {
    const PixelPoint& p = points[i];
    const PixelPoint& a = points[Wrap(i - offset, n)];
    const PixelPoint& b = points[Wrap(i + offset, n)];
    const double la = Dist(a, p), lb = Dist(b, p);
    if (la > 0.0 && lb > 0.0)
    {
      s[i] = ((a[0] - p[0]) * (b[0] - p[0]) + (a[1] - p[1]) * (b[1] - p[1])) / (la * lb);
    }
  }
  return s;
}

std::vector<int> FindKeyPoints(const std::vector<PixelPoint>& points,
  const BoundarySplineOptions& options, std::vector<bool>* sharpOut)
{
  if (points.empty())
  {
    return {};
  }
  const std::vector<bool> sharp = SharpMaxima(Sharpness(points, options.sharpnessOffset), options);
  std::vector<bool> key = sharp;
  FillGaps(key, std::max(1, options.keyPointSpacing));
  std::vector<int> keys;
  for (int i = 0; i < static_cast<int>(key.size()); ++i)
  {
    if (key[i])
    {
      keys.push_back(i);
    }
  }
  if (sharpOut)
  {
    *sharpOut = sharp;
  }
  return keys;
}

LineSingularitySpline FitSpline(const std::vector<PixelPoint>& points, int from, int to)
{
  const int n = static_cast<int>(points.size());
  int l = Wrap(to - from, n);
  if (l == 0)
  {
    l = n; // a single key point: the whole loop
  }
  const PixelPoint& p0 = points[from];
  const PixelPoint& p1 = points[to];
  // f(t) = p0 + (p1 - p0) t + c2 (t^2 - t) + c3 (t^3 - t): both basis terms vanish at the ends.
  double uu = 0, uv = 0, vv = 0, ur[2] = { 0, 0 }, vr[2] = { 0, 0 };
  for (int j = 1; j < l; ++j)
  {
    const double t = static_cast<double>(j) / l;
    const double u = t * t - t, v = t * t * t - t;
    const PixelPoint& p = points[Wrap(from + j, n)];
    for (int d = 0; d < 2; ++d)
    {
      const double r = p[d] - p0[d] - (p1[d] - p0[d]) * t;
      ur[d] += u * r;
      vr[d] += v * r;
    }
    uu += u * u;
    uv += u * v;
    vv += v * v;
  }
  const double det = uu * vv - uv * uv;
  LineSingularitySpline s;
  for (int d = 0; d < 2; ++d)
  {
    double c2 = 0.0, c3 = 0.0;
    if (det > 1e-12 * (uu * vv + 1e-300))
    {
      c2 = (vv * ur[d] - uv * vr[d]) / det;
      c3 = (uu * vr[d] - uv * ur[d]) / det;
    }
    else if (uu > 0.0)
    {
      c2 = ur[d] / uu;
    }
    s.coefficients[0][d] = p0[d];
    s.coefficients[1][d] = p1[d] - p0[d] - c2 - c3;
    s.coefficients[2][d] = c2;
    s.coefficients[3][d] = c3;
  }
  return s;
}

LineSingularitySpline ReversedSpline(const LineSingularitySpline& f)
{
  LineSingularitySpline g = f;
  for (int d = 0; d < 2; ++d)
  {
    const double a0 = f.coefficients[0][d], a1 = f.coefficients[1][d];
    const double a2 = f.coefficients[2][d], a3 = f.coefficients[3][d];
    g.coefficients[0][d] = a0 + a1 + a2 + a3;
    g.coefficients[1][d] = -(a1 + 2.0 * a2 + 3.0 * a3);
    g.coefficients[2][d] = a2 + 3.0 * a3;
    g.coefficients[3][d] = -a3;
  }
  return g;
}

double FitError(
  const std::vector<PixelPoint>& points, int from, int to, const LineSingularitySpline& spline)
{
  const int n = static_cast<int>(points.size());
  int l = Wrap(to - from, n);
  if (l == 0)
  {
    l = n;
  }
  double worst = 0.0;
  for (int j = 0; j <= l; ++j)
  {
    worst =
      std::max(worst, Dist(spline.Evaluate(static_cast<double>(j) / l), points[Wrap(from + j, n)]));
  }
  return worst;
}

namespace
{
// The key points of one shared stretch a[first..first+length-1] (A's indices), the same set in
// both regions: the ends, the sharp key points of either, merged when close (pull), none too
// close to the ends (delete), gaps filled.
std::vector<int> StretchKeys(const Traced& a, const Traced& b, const std::vector<int>& partner,
  int first, int length, const BoundarySplineOptions& o)
{
  const int n = static_cast<int>(a.boundary.points.size());
  struct Candidate
  {
    int offset;
    double sharpness;
  };
  std::vector<Candidate> candidates;
  for (int k = 1; k + 1 < length; ++k)
  {
    const int i = Wrap(first + k, n);
    const int j = partner[i];
    if (a.sharp[i] || b.sharp[j])
    {
      candidates.push_back(
        { k, std::max(a.sharp[i] ? a.sharpness[i] : -1.0, b.sharp[j] ? b.sharpness[j] : -1.0) });
    }
  }
  // Pull: of two candidates closer than mergeDistance, the sharper stays.
  std::vector<Candidate> kept;
  for (const Candidate& c : candidates)
  {
    if (!kept.empty() && c.offset - kept.back().offset < o.mergeDistance)
    {
      if (c.sharpness > kept.back().sharpness)
      {
        kept.back() = c;
      }
      continue;
    }
    kept.push_back(c);
  }
  // Delete: none closer than mergeDistance to the stretch's ends.
  std::vector<int> offsets{ 0 };
  for (const Candidate& c : kept)
  {
    if (c.offset >= o.mergeDistance && length - 1 - c.offset >= o.mergeDistance)
    {
      offsets.push_back(c.offset);
    }
  }
  if (length > 1)
  {
    offsets.push_back(length - 1);
  }
  std::vector<int> filled;
  for (std::size_t k = 0; k < offsets.size(); ++k)
  {
    filled.push_back(offsets[k]);
    if (k + 1 < offsets.size())
    {
      const int gap = offsets[k + 1] - offsets[k];
      const int pieces = (gap + o.keyPointSpacing - 1) / o.keyPointSpacing;
      for (int p = 1; p < pieces; ++p)
      {
        filled.push_back(
          offsets[k] + static_cast<int>(std::lround(static_cast<double>(p) * gap / pieces)));
      }
    }
  }
  return filled;
}
} // namespace

std::vector<RegionBoundary> ExtractLineSingularities(
  const Raster<int>& regions, const BoundarySplineOptions& options)
{
  BoundarySplineOptions o = options;
  o.keyPointSpacing = std::max(1, o.keyPointSpacing);
  o.mergeDistance = std::max(0, o.mergeDistance);
  int labels = 0;
  for (int v : regions.data)
  {
    labels = std::max(labels, v);
  }
  if (static_cast<std::size_t>(labels) > regions.data.size())
  {
    throw Error("region labels must run from 1 to at most the number of pixels, got " +
      std::to_string(labels));
  }
  std::vector<Traced> traced(static_cast<std::size_t>(labels));
  for (int label = 1; label <= labels; ++label)
  {
    Traced& t = traced[label - 1];
    t.boundary = Trace(regions, label, &t.cracks);
    for (int i = 0; i < static_cast<int>(t.cracks.size()); ++i)
    {
      t.indexOfCrack[t.cracks[i]] = i;
    }
    t.sharpness = Sharpness(t.boundary.points, o.sharpnessOffset);
    t.sharp = SharpMaxima(t.sharpness, o);
    t.key = t.sharp;
    t.locked.assign(t.sharp.size(), false);
  }
  // partner[label][i]: the index of point i in the neighbour's boundary, -1 if not shared.
  std::vector<std::vector<int>> partner(traced.size());
  for (Traced& t : traced)
  {
    const std::size_t n = t.boundary.points.size();
    std::vector<int>& p = partner[static_cast<std::size_t>(&t - traced.data())];
    p.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i)
    {
      const int other = t.boundary.outsideRegions[i];
      if (other > 0)
      {
        const auto it = traced[other - 1].indexOfCrack.find(t.cracks[i]);
        if (it != traced[other - 1].indexOfCrack.end())
        {
          p[i] = it->second;
        }
      }
    }
  }
  // Shared stretches: runs of points shared with one neighbour, handled once, from the lower
  // label's side.
  for (int la = 1; la <= labels; ++la)
  {
    Traced& a = traced[la - 1];
    const int n = static_cast<int>(a.boundary.points.size());
    const std::vector<int>& pa = partner[la - 1];
    auto sharedWith = [&](int i) { return pa[i] >= 0 ? a.boundary.outsideRegions[i] : 0; };
    auto continues = [&](int i) { // point i extends the run that point i - 1 is in
      const int h = Wrap(i - 1, n);
      const int lb = sharedWith(i);
      return lb != 0 && sharedWith(h) == lb &&
        pa[i] == Wrap(pa[h] - 1, static_cast<int>(traced[lb - 1].boundary.points.size()));
    };
    int start = -1;
    for (int i = 0; i < n && start < 0; ++i)
    {
      if (!continues(i))
      {
        start = i;
      }
    }
    if (start < 0)
    {
      continue; // the whole loop is one stretch: it has no ends to anchor, left as it is
    }
    for (int k = 0; k < n;)
    {
      const int i = Wrap(start + k, n);
      const int lb = sharedWith(i);
      int length = 1;
      while (k + length < n && continues(Wrap(start + k + length, n)))
      {
        ++length;
      }
      if (lb > la)
      {
        Traced& b = traced[lb - 1];
        const std::vector<int> offsets = StretchKeys(a, b, pa, i, length, o);
        for (int m = 0; m < length; ++m)
        {
          const int ia = Wrap(i + m, n);
          a.key[ia] = false;
          b.key[pa[ia]] = false;
          a.locked[ia] = true;
          b.locked[pa[ia]] = true;
        }
        for (int off : offsets)
        {
          const int ia = Wrap(i + off, n);
          a.key[ia] = true;
          b.key[pa[ia]] = true;
        }
      }
      k += length;
    }
  }
  // Delete: free key points too close to a shared stretch's key points; then fill the gaps.
  for (Traced& t : traced)
  {
    const int n = static_cast<int>(t.key.size());
    for (int i = 0; i < n; ++i)
    {
      if (!t.key[i] || t.locked[i])
      {
        continue;
      }
      for (int k = -o.mergeDistance + 1; k < o.mergeDistance; ++k)
      {
        const int j = Wrap(i + k, n);
        if (k != 0 && t.locked[j] && t.key[j])
        {
          t.key[i] = false;
          break;
        }
      }
    }
    FillGaps(t.key, o.keyPointSpacing);
  }
  // Fit, then give each shared piece's neighbour the same curve reversed.
  std::vector<std::map<int, int>> splineStartingAt(traced.size());
  for (Traced& t : traced)
  {
    RegionBoundary& b = t.boundary;
    for (int i = 0; i < static_cast<int>(t.key.size()); ++i)
    {
      if (t.key[i])
      {
        b.keyPoints.push_back(i);
      }
    }
    const std::size_t m = b.keyPoints.size();
    for (std::size_t k = 0; k < m; ++k)
    {
      LineSingularitySpline s = FitSpline(b.points, b.keyPoints[k], b.keyPoints[(k + 1) % m]);
      s.region = b.region;
      splineStartingAt[b.region - 1][b.keyPoints[k]] = static_cast<int>(k);
      b.splines.push_back(s);
    }
  }
  for (int la = 1; la <= labels; ++la)
  {
    RegionBoundary& a = traced[la - 1].boundary;
    const int n = static_cast<int>(a.points.size());
    const std::size_t m = a.keyPoints.size();
    for (std::size_t k = 0; k < m; ++k)
    {
      const int from = a.keyPoints[k], to = a.keyPoints[(k + 1) % m];
      const int lb = partner[la - 1][from] >= 0 ? a.outsideRegions[from] : 0;
      if (lb <= la)
      {
        continue;
      }
      bool shared = true;
      for (int j = from; shared; j = Wrap(j + 1, n))
      {
        shared = partner[la - 1][j] >= 0 && a.outsideRegions[j] == lb;
        if (j == to)
        {
          break;
        }
      }
      if (!shared)
      {
        continue;
      }
      RegionBoundary& b = traced[lb - 1].boundary;
      const auto it = splineStartingAt[lb - 1].find(partner[la - 1][to]);
      if (it == splineStartingAt[lb - 1].end())
      {
        continue;
      }
      const std::size_t mb = b.keyPoints.size();
      const int bs = it->second;
      if (b.keyPoints[(static_cast<std::size_t>(bs) + 1) % mb] != partner[la - 1][from])
      {
        continue;
      }
      LineSingularitySpline& sa = a.splines[k];
      LineSingularitySpline& sb = b.splines[static_cast<std::size_t>(bs)];
      const bool inwardB = sb.inwardContinuous;
      sb = ReversedSpline(sa);
      sb.region = lb;
      sb.inwardContinuous = inwardB;
      sa.neighbourRegion = lb;
      sa.neighbourSpline = bs;
      sb.neighbourRegion = la;
      sb.neighbourSpline = static_cast<int>(k);
    }
  }
  std::vector<RegionBoundary> out;
  for (Traced& t : traced)
  {
    if (!t.boundary.points.empty())
    {
      out.push_back(std::move(t.boundary));
    }
  }
  UnifyContinuity(out);
  return out;
}

void UnifyContinuity(std::vector<RegionBoundary>& boundaries)
{
  std::map<int, RegionBoundary*> byRegion;
  for (RegionBoundary& b : boundaries)
  {
    byRegion[b.region] = &b;
  }
  for (RegionBoundary& b : boundaries)
  {
    for (LineSingularitySpline& s : b.splines)
    {
      const auto it = byRegion.find(s.neighbourRegion);
      if (s.neighbourRegion > 0 && it != byRegion.end() && s.neighbourSpline >= 0 &&
        static_cast<std::size_t>(s.neighbourSpline) < it->second->splines.size())
      {
        s.outwardContinuous =
          it->second->splines[static_cast<std::size_t>(s.neighbourSpline)].inwardContinuous;
      }
    }
  }
}

} // namespace tfd
