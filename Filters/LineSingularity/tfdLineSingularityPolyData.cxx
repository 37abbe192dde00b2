#include "tfdLineSingularityPolyData.h"

#include "tfdPixelRaster.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>

namespace tfd
{

namespace
{
// Spline polyline samples: about one per pixel of length, at least two.
int SamplesFor(const LineSingularitySpline& s)
{
  double length = 0.0;
  PixelPoint previous = s.Evaluate(0.0);
  for (int k = 1; k <= 16; ++k)
  {
    const PixelPoint p = s.Evaluate(k / 16.0);
    length += std::hypot(p[0] - previous[0], p[1] - previous[1]);
    previous = p;
  }
  return std::max(2, static_cast<int>(std::ceil(length)) + 1);
}

const char* TypeName(LineSingularityType type)
{
  switch (type)
  {
    case LineSingularityType::Dual:
      return "dual";
    case LineSingularityType::Single:
      return "single";
    case LineSingularityType::Separatrix:
      return "separatrix";
  }
  return "";
}

vtkSmartPointer<vtkIntArray> IntArray(const char* name)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  return a;
}

} // namespace

void WriteSplinePolyData(
  vtkImageData* image, const std::vector<RegionBoundary>& boundaries, vtkPolyData* out)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  auto region = IntArray("RegionId"), id = IntArray("SplineId");
  auto inward = IntArray("InwardContinuous"), outward = IntArray("OutwardContinuous");
  auto type = IntArray("Type"), neighbour = IntArray("NeighbourRegion");
  auto neighbourSpline = IntArray("NeighbourSpline");
  vtkNew<vtkStringArray> typeName;
  typeName->SetName("TypeName");
  vtkNew<vtkDoubleArray> coefficients;
  coefficients->SetName("Coefficients");
  coefficients->SetNumberOfComponents(8);
  for (const RegionBoundary& b : boundaries)
  {
    for (std::size_t k = 0; k < b.splines.size(); ++k)
    {
      const LineSingularitySpline& sp = b.splines[k];
      const int n = SamplesFor(sp);
      lines->InsertNextCell(n);
      for (int j = 0; j < n; ++j)
      {
        const std::array<double, 3> xyz =
          PixelToWorld(image, sp.Evaluate(static_cast<double>(j) / (n - 1)));
        lines->InsertCellPoint(points->InsertNextPoint(xyz.data()));
      }
      region->InsertNextValue(b.region);
      id->InsertNextValue(static_cast<int>(k));
      inward->InsertNextValue(sp.inwardContinuous);
      outward->InsertNextValue(sp.outwardContinuous);
      type->InsertNextValue(static_cast<int>(sp.Type()));
      typeName->InsertNextValue(TypeName(sp.Type()));
      neighbour->InsertNextValue(sp.neighbourRegion);
      neighbourSpline->InsertNextValue(sp.neighbourSpline);
      double c[8];
      for (int i = 0; i < 4; ++i)
      {
        c[2 * i] = sp.coefficients[i][0];
        c[2 * i + 1] = sp.coefficients[i][1];
      }
      coefficients->InsertNextTuple(c);
    }
  }
  out->SetPoints(points);
  out->SetLines(lines);
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{
         region, id, inward, outward, type, typeName, coefficients, neighbour, neighbourSpline })
  {
    out->GetCellData()->AddArray(a);
  }
}

void WriteBoundaryPolyData(
  vtkImageData* image, const std::vector<RegionBoundary>& boundaries, vtkPolyData* out)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts, lines;
  vtkNew<vtkUnsignedCharArray> key;
  key->SetName("KeyPoint");
  auto vertRegion = IntArray("RegionId");
  std::vector<int> lineRegions;
  for (const RegionBoundary& b : boundaries)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    const vtkIdType n = static_cast<vtkIdType>(b.points.size());
    std::vector<unsigned char> isKey(b.points.size(), 0);
    for (int k : b.keyPoints)
    {
      isKey[static_cast<std::size_t>(k)] = 1;
    }
    lines->InsertNextCell(n + 1);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const std::array<double, 3> xyz = PixelToWorld(image, b.points[static_cast<std::size_t>(i)]);
      points->InsertNextPoint(xyz.data());
      key->InsertNextValue(isKey[static_cast<std::size_t>(i)]);
      lines->InsertCellPoint(first + i);
      if (isKey[static_cast<std::size_t>(i)])
      {
        const vtkIdType v = first + i;
        verts->InsertNextCell(1, &v);
        vertRegion->InsertNextValue(b.region);
      }
    }
    lines->InsertCellPoint(first); // closed
    lineRegions.push_back(b.region);
  }
  for (int r : lineRegions)
  {
    vertRegion->InsertNextValue(r); // cell order: vertices, then lines
  }
  out->SetPoints(points);
  out->SetVerts(verts);
  out->SetLines(lines);
  out->GetPointData()->AddArray(key);
  out->GetCellData()->AddArray(vertRegion);
}

} // namespace tfd
