// SurfaceDesign: design elements placed on a surface (paper 1, section VII-C).
//
// Each element is the planar element of Design/ (every type: regular, wedge, trisector, node,
// center, saddle, focus by twist, order N) carried to the surface by the geodesic polar map of
// its centre (PolarMap.h): at a vertex q at geodesic distance r and polar angle theta its
// deviator is the planar term's (CompileTerm, AccumulateTerm) at zeta = r e^{i theta}, decay
// exp(-d r^2) included, carried into q's frame by the parallel-transported frame angle phi:
//
//   w_q = e^{2 i phi_q} * w_planar(r_q cos theta_q, r_q sin theta_q).
//
// The polar angle 0 is the element's reference direction, so the element's rotation turns it
// about that direction exactly as in the plane; a regular element's eigenvector may be given in
// 3D and is then projected onto the tangent plane. An element reaches as far as the planar
// cut-off radius of the tolerance (BasisField.h): beyond it, its weight is negligible and its
// polar map is not computed. The design's field is the sum of the elements (paper 1's plain
// sum; the exact combination is planar only), plus an input field times a weight.
//
// Each element keeps its polar map and contribution, so changing one element recomputes only
// its map; the field is the sum of the kept contributions.
#ifndef tfd_SurfaceDesign_h
#define tfd_SurfaceDesign_h

#include "BasisField.h"
#include "DesignElement.h"
#include "Design.h"
#include "PolarMap.h"
#include "SurfaceField.h"
#include "SurfaceMesh.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace tfd
{

struct SurfaceElement
{
  /// The planar element whose pattern is carried: type, rotation (counterclockwise from the
  /// reference direction, about the normal), scale, decay, twist, magnitude, order, matrix.
  /// Its 2D centre is not used, nor its direction when `direction` is set.
  DesignElement pattern;
  /// In 3D: the element sits at the closest point of the surface, which must be within 5% of
  /// the surface's bounding-box diagonal.
  SurfaceMesh::Vector center = { 0.0, 0.0, 0.0 };
  /// The 3D direction of polar angle 0, projected onto the tangent plane at the centre.
  /// Unset: the global x axis, or the y axis where x is within 25 degrees of the normal.
  std::optional<SurfaceMesh::Vector> reference;
  /// Regular elements: the eigenvector in 3D, projected onto the tangent plane (overrides
  /// pattern.direction). Unset: pattern.direction, in the reference frame.
  std::optional<SurfaceMesh::Vector> direction;
};

/// An element as placed: where it sits, its frame, its term, its map and what it adds.
struct PlacedElement
{
  SurfacePoint point;
  SurfaceMesh::Vector reference = { 1.0, 0.0, 0.0 }; ///< unit, tangent at the point
  BasisTerm term; ///< centred at the origin of the polar map
  double reach = 0.0; ///< geodesic distance beyond which the element is negligible
  PolarMap map;
  std::vector<double> u, v; ///< per map vertex: its deviator in that vertex's frame
};

class SurfaceDesign
{
public:
  /// A design on `mesh` (which must outlive it). decay >= 0 is the default of elements that
  /// set none; tolerance >= 0 the weight below which an element is negligible (its reach).
  explicit SurfaceDesign(const SurfaceMesh& mesh, double decay = 1.0, double tolerance = 1e-9);

  /// Replaces every element; their maps are computed in parallel. Throws tfd::Error naming
  /// a bad element (the design is then unchanged).
  void SetElements(const std::vector<SurfaceElement>& elements);
  /// Appends one element and returns its index.
  std::size_t AddElement(const SurfaceElement& element);
  /// Changes element i (moves it, turns it, ...): only its map is recomputed.
  void SetElement(std::size_t i, const SurfaceElement& element);
  void RemoveElement(std::size_t i);

  std::size_t NumberOfElements() const { return this->Elements.size(); }
  const SurfaceElement& Element(std::size_t i) const { return this->Elements.at(i); }
  const PlacedElement& Placed(std::size_t i) const { return this->Placements.at(i); }

  /// An input field (one value per vertex; mu may be empty) added with weight to the
  /// elements' sum, as the planar design adds its input tensors. Weight 0 removes it.
  void SetInput(const SurfaceField& field, double weight);

  /// The design's field: per vertex, in the vertex's frame. Its mu is the input's times the
  /// weight (empty without an input mu: designed fields are traceless).
  SurfaceField Field() const;

  /// Places one element as SetElement does, without keeping it; `index` names it in errors.
  PlacedElement Place(const SurfaceElement& element, std::size_t index) const;

private:
  /// Place's first part: checks the element, finds its point, frame, term and reach.
  PlacedElement Locate(const SurfaceElement& element, std::size_t index) const;
  /// Place's second part: the element's polar map and its contribution at every map vertex.
  void Carry(PlacedElement& placed) const;

  const SurfaceMesh* Mesh;
  PolarMapper Mapper;
  SurfaceLocator Locator;
  double Decay, Tolerance;
  std::vector<SurfaceElement> Elements;
  std::vector<PlacedElement> Placements;
  SurfaceField Input;
  double InputWeight = 0.0;
};

/// The direction of polar angle 0 where none is given, at a point of the surface with this unit
/// normal: the global x axis, or the y axis where x is within 25 degrees of the normal (to be
/// projected onto the tangent plane).
SurfaceMesh::Vector DefaultReferenceAxis(const SurfaceMesh::Vector& normal);

/// The elements of a surface design file (DesignElement's worldCenter, reference and, for a
/// regular element, worldDirection) as SurfaceElements.
std::vector<SurfaceElement> SurfaceElementsOf(const Design& design);

} // namespace tfd

#endif
