#include "tfdBrushStrokePolyData.h"

#include "tfdPixelRaster.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>

namespace tfd
{

vtkSmartPointer<vtkPolyData> BrushStrokesToPolyData(
  vtkImageData* image, const std::vector<BrushStroke>& strokes)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> width;
  width->SetName("Width");
  vtkNew<vtkUnsignedCharArray> color;
  color->SetName("Color");
  color->SetNumberOfComponents(3);
  vtkNew<vtkIntArray> layer;
  layer->SetName("Layer");
  const double dx = std::abs(image->GetSpacing()[0]);
  for (const BrushStroke& s : strokes)
  {
    // A dab (one point) is a polyline of its point twice: VTK's lines have at least two points,
    // and a stroke draws a zero-length segment as a dab.
    const std::size_t n = std::max<std::size_t>(2, s.points.size());
    lines->InsertNextCell(static_cast<vtkIdType>(n));
    for (std::size_t k = 0; k < n; ++k)
    {
      const auto& p = s.points[std::min(k, s.points.size() - 1)];
      lines->InsertCellPoint(points->InsertNextPoint(PixelToWorld(image, p).data()));
    }
    width->InsertNextValue(2.0 * s.radius * dx);
    const unsigned char rgb[3] = { static_cast<unsigned char>(s.color[0]),
      static_cast<unsigned char>(s.color[1]), static_cast<unsigned char>(s.color[2]) };
    color->InsertNextTypedTuple(rgb);
    layer->InsertNextValue(s.layer);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetLines(lines);
  out->GetCellData()->AddArray(width);
  out->GetCellData()->AddArray(color);
  out->GetCellData()->AddArray(layer);
  return out;
}

std::string PolyDataToBrushStrokes(
  vtkPolyData* polydata, vtkImageData* image, std::vector<BrushStroke>& strokes)
{
  strokes.clear();
  if (!polydata || !image)
  {
    return "no strokes or no image";
  }
  const vtkIdType n = polydata->GetNumberOfCells();
  if (polydata->GetNumberOfLines() != n)
  {
    return "the strokes must be polylines only";
  }
  vtkDataArray* width = polydata->GetCellData()->GetArray("Width");
  vtkDataArray* color = polydata->GetCellData()->GetArray("Color");
  vtkDataArray* layer = polydata->GetCellData()->GetArray("Layer");
  if (!width || !color || !layer || width->GetNumberOfTuples() != n ||
    color->GetNumberOfTuples() != n || layer->GetNumberOfTuples() != n ||
    width->GetNumberOfComponents() != 1 || color->GetNumberOfComponents() != 3 ||
    layer->GetNumberOfComponents() != 1)
  {
    return "the strokes need the cell arrays Width (1 component), Color (3) and Layer (1), one "
           "value per polyline";
  }
  const double dx = std::abs(image->GetSpacing()[0]);
  vtkNew<vtkIdList> ids;
  vtkCellArray* lines = polydata->GetLines();
  lines->InitTraversal();
  for (vtkIdType c = 0; lines->GetNextCell(ids); ++c)
  {
    BrushStroke s;
    s.radius = 0.5 * width->GetComponent(c, 0) / dx;
    for (int k = 0; k < 3; ++k)
    {
      s.color[k] = color->GetComponent(c, k);
      if (!(s.color[k] >= 0.0 && s.color[k] <= 255.0))
      {
        return "stroke " + std::to_string(c) + ": Color must be within 0..255";
      }
    }
    const double l = layer->GetComponent(c, 0);
    if (!(l >= 0.0 && l < 1e6))
    {
      return "stroke " + std::to_string(c) + ": Layer must be a whole number >= 0";
    }
    s.layer = static_cast<int>(l);
    if (!(s.radius > 0.0) || !std::isfinite(s.radius))
    {
      return "stroke " + std::to_string(c) + ": Width must be a positive number";
    }
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double xyz[3];
      polydata->GetPoint(ids->GetId(k), xyz);
      s.points.push_back(WorldToPixel(image, xyz));
      if (!std::isfinite(s.points.back()[0]) || !std::isfinite(s.points.back()[1]))
      {
        return "stroke " + std::to_string(c) + ": a point is not finite";
      }
    }
    if (s.points.empty())
    {
      return "stroke " + std::to_string(c) + " has no points";
    }
    strokes.push_back(std::move(s));
  }
  return "";
}

} // namespace tfd
