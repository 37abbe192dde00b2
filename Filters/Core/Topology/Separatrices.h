// Separatrices: the hyperstreamlines that leave wedges and trisectors (paper 1, section VI-A,
// following Delmarcelle-Hesselink and Tricoche).
//
// Near a first-order degenerate point p0 the field is linear: with (X, Y) = p - p0,
// u = a X + b Y and v = c X + d Y (w = u + i v the deviator). A ray at angle theta is a major
// separatrix direction where the major eigenvector on the ray points along the ray: arg w(theta)
// = 2 theta, i.e. u sin 2theta - v cos 2theta = 0 with u cos 2theta + v sin 2theta > 0. With
// t = tan(theta) the first condition is the cubic
//     d t^3 + (2b + c) t^2 + (2a - d) t - c = 0,
// whose real roots give one line each: one of its two rays is a major separatrix, the opposite
// one a minor separatrix. A trisector has three roots; a wedge one or three.
#ifndef tfd_Separatrices_h
#define tfd_Separatrices_h

#include "DegeneratePoints.h"
#include "Hyperstreamlines.h"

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

struct Separatrix
{
  Trace trace;
  std::size_t seed = 0; ///< index of the degenerate point it leaves
  EigenFamily family = EigenFamily::Major;
};

/// Traces the separatrices of every wedge and trisector in points, for the families asked for,
/// stopping at the other points of `points`.
std::vector<Separatrix> TraceSeparatrices(const TriangleMesh& mesh, const double* u,
  const double* v, const std::vector<DegeneratePoint>& points, bool major, bool minor,
  const TraceOptions& options);

} // namespace tfd

#endif
