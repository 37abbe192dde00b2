#include "tfdPlanarDomain.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>

namespace tfd
{

namespace
{
// The most points along an image axis: far beyond any field's, and nx * ny fits a vtkIdType.
constexpr long long MaximumImageSide = 1LL << 30;

bool IsIdentity(vtkMatrix3x3* m)
{
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (m->GetElement(r, c) != (r == c ? 1.0 : 0.0))
      {
        return false;
      }
    }
  }
  return true;
}

std::string ReadImage(vtkImageData* image, PlanarDomain& d)
{
  int ext[6];
  image->GetExtent(ext);
  if (ext[0] > ext[1] || ext[2] > ext[3] || ext[4] > ext[5])
  {
    return "the input image is empty";
  }
  if (ext[4] != ext[5])
  {
    return "the input image is 3D (" + std::to_string(ext[5] - ext[4] + 1LL) +
      " z slices); tensor fields here live on 2D images with one z slice";
  }
  // In 64 bits: an extent from a file may span more than an int holds.
  const long long width = ext[1] - static_cast<long long>(ext[0]) + 1;
  const long long height = ext[3] - static_cast<long long>(ext[2]) + 1;
  if (width > MaximumImageSide || height > MaximumImageSide)
  {
    return "the input image is " + std::to_string(width) + " x " + std::to_string(height) +
      " points, more than " + std::to_string(MaximumImageSide) + " along an axis";
  }
  d.fromImage = true;
  d.numberOfPoints = image->GetNumberOfPoints();
  const int nx = static_cast<int>(width), ny = static_cast<int>(height);
  const double* origin = image->GetOrigin();
  const double* spacing = image->GetSpacing();
  // A zero, negative or infinite spacing, or a far corner beyond the doubles, gives cells that
  // are not counterclockwise triangles of positive area, which every filter relies on.
  for (int k = 0; k < 2; ++k)
  {
    const double last = origin[k] + ext[2 * k + 1] * spacing[k];
    const double first = origin[k] + ext[2 * k] * spacing[k];
    if (!(spacing[k] > 0.0) || !std::isfinite(spacing[k]) || !std::isfinite(first) ||
      !std::isfinite(last))
    {
      return std::string("the input image's ") + (k == 0 ? "x" : "y") +
        " axis is unusable (origin " + std::to_string(origin[k]) + ", spacing " +
        std::to_string(spacing[k]) + "): the spacing must be positive and every point finite";
    }
  }
  if (IsIdentity(image->GetDirectionMatrix()))
  {
    d.isGrid = true;
    d.grid.origin[0] = origin[0] + ext[0] * spacing[0];
    d.grid.origin[1] = origin[1] + ext[2] * spacing[1];
    d.grid.spacing[0] = spacing[0];
    d.grid.spacing[1] = spacing[1];
    d.grid.size[0] = nx;
    d.grid.size[1] = ny;
    return {};
  }
  // A rotated image: explicit points, cells split as TriangleMesh::FromGrid splits them, wound
  // counterclockwise in the plane (a mirroring direction matrix reverses index order).
  // The direction's in-plane part decides the cells' shape: singular, they collapse to lines.
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  const double inPlane = direction->GetElement(0, 0) * direction->GetElement(1, 1) -
    direction->GetElement(0, 1) * direction->GetElement(1, 0);
  if (!(std::abs(inPlane) > 1e-12) || !std::isfinite(inPlane))
  {
    return "the input image's direction matrix turns its x and y axes out of the plane or onto "
           "one line (in-plane determinant " + std::to_string(inPlane) + ")";
  }
  const bool mirrored = inPlane < 0.0;
  d.xy.resize(2 * d.numberOfPoints);
  for (vtkIdType k = 0; k < d.numberOfPoints; ++k)
  {
    double p[3];
    image->GetPoint(k, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
    {
      return "input point " + std::to_string(k) + " has a NaN or infinite coordinate (the " +
        "image's direction matrix is too large)";
    }
    d.xy[2 * k] = p[0];
    d.xy[2 * k + 1] = p[1];
  }
  for (int j = 0; j + 1 < ny; ++j)
  {
    for (int i = 0; i + 1 < nx; ++i)
    {
      const TriangleMesh::Id a = static_cast<TriangleMesh::Id>(j) * nx + i, b = a + 1,
                             c = a + nx + 1, e = a + nx;
      if (mirrored)
      {
        d.triangles.insert(d.triangles.end(), { a, c, b, a, e, c });
      }
      else
      {
        d.triangles.insert(d.triangles.end(), { a, b, c, a, c, e });
      }
    }
  }
  d.coordinates = d.xy.data();
  d.stride = 2;
  d.triangleIds = d.triangles.data();
  d.numberOfTriangles = static_cast<vtkIdType>(d.triangles.size() / 3);
  return {};
}

std::string ReadMesh(vtkPolyData* mesh, PlanarDomain& d)
{
  const vtkIdType np = mesh->GetNumberOfPoints();
  if (np == 0 || mesh->GetNumberOfCells() == 0)
  {
    return "the input mesh is empty";
  }
  if (mesh->GetNumberOfVerts() || mesh->GetNumberOfLines() || mesh->GetNumberOfStrips())
  {
    return "the input mesh has vertex, line or strip cells; only triangles are supported";
  }
  vtkPoints* points = mesh->GetPoints();
  double bounds[6];
  points->GetBounds(bounds);
  d.numberOfPoints = np;
  double zmin = VTK_DOUBLE_MAX, zmax = -VTK_DOUBLE_MAX;
  // Double points are used in place (stride 3); others are copied to xy. The raw pointer is taken
  // once: GetPointer marks the array modified, which is a global atomic.
  auto* doubleArray = vtkDoubleArray::FastDownCast(points->GetData());
  const double* doubles = doubleArray ? doubleArray->GetPointer(0) : nullptr;
  if (doubles)
  {
    d.coordinates = doubles;
    d.stride = 3;
  }
  else
  {
    d.xy.resize(2 * np);
    d.coordinates = d.xy.data();
    d.stride = 2;
  }
  std::atomic<vtkIdType> firstBad(np);
  vtkSMPThreadLocal<std::array<double, 2>> zrange(
    std::array<double, 2>{ VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX });
  vtkSMPTools::For(0, np, [&](vtkIdType begin, vtkIdType end) {
    std::array<double, 2>& z = zrange.Local();
    for (vtkIdType k = begin; k < end; ++k)
    {
      double buffer[3];
      const double* p = doubles ? doubles + 3 * k : buffer;
      if (!doubles)
      {
        points->GetPoint(k, buffer);
      }
      if (!std::isfinite(p[0] + p[1] + p[2]))
      {
        vtkIdType seen = firstBad.load();
        while (k < seen && !firstBad.compare_exchange_weak(seen, k))
        {
        }
        return;
      }
      if (!doubles)
      {
        d.xy[2 * k] = p[0];
        d.xy[2 * k + 1] = p[1];
      }
      z[0] = std::min(z[0], p[2]);
      z[1] = std::max(z[1], p[2]);
    }
  });
  if (firstBad < np)
  {
    return "input point " + std::to_string(firstBad.load()) +
      " has a NaN or infinite coordinate";
  }
  for (const auto& z : zrange)
  {
    zmin = std::min(zmin, z[0]);
    zmax = std::max(zmax, z[1]);
  }
  const double diagonal = std::hypot(bounds[1] - bounds[0], bounds[3] - bounds[2]);
  if (zmax - zmin > 1e-9 * std::max(diagonal, 1.0))
  {
    return "the input mesh is not planar (z varies from " + std::to_string(zmin) + " to " +
      std::to_string(zmax) + "); fields on curved surfaces are not supported yet";
  }
  vtkCellArray* polys = mesh->GetPolys();
  const vtkIdType nc = polys->GetNumberOfCells();
  const double areaFloor = 1e-14 * diagonal * diagonal;
  d.numberOfTriangles = nc;
  const double* xyz = d.coordinates;
  const int stride = d.stride;
  // One parallel pass over the offsets and connectivity arrays (32- or 64-bit storage) checks
  // every cell; the first bad cell (lowest id) is the one reported.
  auto check = [&](const auto* offsets, const auto* connectivity, bool& clockwise) -> std::string {
    std::atomic<vtkIdType> first(nc);
    std::atomic<bool> anyClockwise(false);
    vtkSMPTools::For(0, nc, [&](vtkIdType begin, vtkIdType end) {
      bool cw = false;
      for (vtkIdType cell = begin; cell < end && cell < first.load(); ++cell)
      {
        const auto at = offsets[cell];
        bool bad = offsets[cell + 1] - at != 3;
        if (!bad)
        {
          const vtkIdType ia = connectivity[at], ib = connectivity[at + 1], ic = connectivity[at + 2];
          bad = ia < 0 || ib < 0 || ic < 0 || ia >= np || ib >= np || ic >= np;
          if (!bad)
          {
            const double* p = xyz + stride * ia;
            const double* q = xyz + stride * ib;
            const double* r = xyz + stride * ic;
            const double twice = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
            bad = !(0.5 * std::abs(twice) > areaFloor);
            cw = cw || twice < 0.0;
          }
        }
        if (bad)
        {
          vtkIdType seen = first.load();
          while (cell < seen && !first.compare_exchange_weak(seen, cell))
          {
          }
          break; // later cells of this range cannot be first
        }
      }
      if (cw)
      {
        anyClockwise = true;
      }
    });
    clockwise = anyClockwise;
    const vtkIdType cell = first.load();
    if (cell == nc)
    {
      return {};
    }
    const auto count = offsets[cell + 1] - offsets[cell];
    if (count != 3)
    {
      return "input cell " + std::to_string(cell) + " has " + std::to_string(count) +
        " points; only triangles are supported (vtkTriangleFilter converts polygons)";
    }
    for (int k = 0; k < 3; ++k)
    {
      const auto id = connectivity[offsets[cell] + k];
      if (id < 0 || id >= np)
      {
        return "input cell " + std::to_string(cell) + " refers to a point that does not exist";
      }
    }
    return "input triangle " + std::to_string(cell) + " has zero area";
  };
  // Copies the triangles (three ids each), turning clockwise ones around.
  auto copy = [&](const auto* connectivity) {
    d.triangles.resize(3 * nc);
    vtkSMPTools::For(0, nc, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType cell = begin; cell < end; ++cell)
      {
        TriangleMesh::Id ia = connectivity[3 * cell], ib = connectivity[3 * cell + 1],
                         ic = connectivity[3 * cell + 2];
        const double* p = xyz + stride * ia;
        const double* q = xyz + stride * ib;
        const double* r = xyz + stride * ic;
        if ((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]) < 0.0)
        {
          std::swap(ib, ic);
        }
        d.triangles[3 * cell] = ia;
        d.triangles[3 * cell + 1] = ib;
        d.triangles[3 * cell + 2] = ic;
      }
    });
    d.triangleIds = d.triangles.data();
  };
  bool clockwise = false;
  std::string why;
  if (polys->IsStorage64Bit())
  {
    const auto* connectivity = polys->GetConnectivityArray64()->GetPointer(0);
    why = check(polys->GetOffsetsArray64()->GetPointer(0), connectivity, clockwise);
    if (why.empty() && !clockwise && sizeof(*connectivity) == sizeof(TriangleMesh::Id))
    {
      // Every cell a counterclockwise triangle: the connectivity array is the triangle list.
      d.triangleIds = reinterpret_cast<const TriangleMesh::Id*>(connectivity);
    }
    else if (why.empty())
    {
      copy(connectivity);
    }
  }
  else
  {
    const auto* connectivity = polys->GetConnectivityArray32()->GetPointer(0);
    why = check(polys->GetOffsetsArray32()->GetPointer(0), connectivity, clockwise);
    if (why.empty())
    {
      copy(connectivity);
    }
  }
  return why;
}
} // namespace

std::string ReadPlanarDomain(vtkDataSet* input, PlanarDomain& domain)
{
  // Start afresh but keep the vectors' memory: a filter that reads its input again and again
  // then reuses it.
  std::vector<double> xy = std::move(domain.xy);
  std::vector<TriangleMesh::Id> triangles = std::move(domain.triangles);
  xy.clear();
  triangles.clear();
  domain = PlanarDomain();
  domain.xy = std::move(xy);
  domain.triangles = std::move(triangles);
  if (auto* image = vtkImageData::SafeDownCast(input))
  {
    return ReadImage(image, domain);
  }
  if (auto* mesh = vtkPolyData::SafeDownCast(input))
  {
    return ReadMesh(mesh, domain);
  }
  return std::string("unsupported input type ") + (input ? input->GetClassName() : "(none)") +
    "; expected vtkImageData or vtkPolyData";
}

TriangleMesh MakeTriangleMesh(const PlanarDomain& domain)
{
  if (domain.isGrid)
  {
    return TriangleMesh::FromGrid(domain.grid);
  }
  // ReadPlanarDomain checked the ids and made sure the triangles are counterclockwise.
  return TriangleMesh::View(domain.coordinates, domain.stride, domain.numberOfPoints,
    domain.triangleIds, domain.numberOfTriangles);
}

} // namespace tfd
