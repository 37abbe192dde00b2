// Separatrices: the hyperstreamlines that leave the degenerate points with hyperbolic sectors
// (paper 1, section VI-A, following Delmarcelle-Hesselink and Tricoche): wedges, trisectors,
// saddles and the negative higher-order points.
//
// Near a first-order degenerate point p0 the field is linear: with (X, Y) = p - p0,
// u = a X + b Y and v = c X + d Y (w = u + i v the deviator). A ray at angle theta is a major
// separatrix direction where the major eigenvector on the ray points along the ray: arg w(theta)
// = 2 theta, i.e. u sin 2theta - v cos 2theta = 0 with u cos 2theta + v sin 2theta > 0. With
// t = tan(theta) the first condition is the cubic
//     d t^3 + (2b + c) t^2 + (2a - d) t - c = 0,
// whose real roots give one line each: one of its two rays is a major separatrix, the opposite
// one a minor separatrix. A trisector has three roots; a wedge one or three.
//
// A merged point (a cluster of first-order points) has no one linear field. Its rays are where the
// eigenvector is radial on a circle around it: with w(theta) the deviator on the circle, the
// major rays are where arg w(theta) = 2 theta, the minor ones where arg w(theta) = 2 theta + pi.
// w(theta) exp(-2i theta) winds 2i - 2 times (i the tensor index), so a point without elliptic
// sectors (i <= 0) has 2 - 2i rays of each family: a saddle 4, an order -n/2 point 2 + n. Points
// of positive index other than wedges (nodes, centers, foci, higher-positive) have none.
#ifndef tfd_Separatrices_h
#define tfd_Separatrices_h

#include "DegeneratePoints.h"
#include "Hyperstreamlines.h"

#include <functional>
#include <vector>

namespace tfd
{

/// The linear deviator field in triangle t: u = a X + b Y + u0, v = c X + d Y + v0 about the
/// triangle's first corner. Returns the gradient {a, b, c, d}.
std::array<double, 4> LinearField(const TriangleMesh& mesh, const double* u, const double* v,
  TriangleMesh::Id t);

/// Angles (radians, in [0, 2 pi)) of the separatrix rays of the given family for the linear
/// field {a, b, c, d}.
std::vector<double> SeparatrixAngles(const std::array<double, 4>& gradient, EigenFamily family);

/// The roots of f over [0, span) as sign changes over `samples` steps, refined by bisection; an
/// exact zero at a sample is a root (span itself is the start again and is left out). f may
/// return NaN where it is undefined: no root is looked for next to such a sample.
std::vector<double> SignChangeRoots(
  const std::function<double(double)>& f, double span, int samples);

/// The radius, in typical edge lengths, of the circle on which a merged point's rays are found;
/// its separatrices start on it.
constexpr double RadialSeparatrixRadius = 4.0;

/// Angles (radians, in [0, 2 pi)) of the rays from (x, y) along which field's eigenvector is
/// radial on the circle of `radius` (major: along the ray; minor: across it), as sign changes of
/// the misalignment over 720 samples refined by bisection. Parts of the circle outside the mesh
/// are skipped.
std::vector<double> RadialSeparatrixAngles(
  const EigenvectorField& field, double x, double y, double radius);

/// Whether separatrices leave a point of this type: wedges, trisectors, saddles and the negative
/// higher-order points (the types with hyperbolic sectors and no elliptic ones).
bool HasSeparatrices(DegenerateType type);

struct Separatrix
{
  Trace trace;
  std::size_t seed = 0; ///< index of the degenerate point it leaves
  EigenFamily family = EigenFamily::Major;
};

/// Traces the separatrices of every point of `points` that HasSeparatrices, for the
/// families asked for, stopping at the other points of `points`. Wedges' and trisectors' rays
/// come from SeparatrixAngles in their triangle and start 0.05 edge lengths out; the others'
/// from RadialSeparatrixAngles and start on its circle. Each trace begins with the point itself.
std::vector<Separatrix> TraceSeparatrices(const TriangleMesh& mesh, const double* u,
  const double* v, const std::vector<DegeneratePoint>& points, bool major, bool minor,
  const TraceOptions& options);

} // namespace tfd

#endif
