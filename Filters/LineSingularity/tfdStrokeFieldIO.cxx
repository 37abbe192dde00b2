#include "tfdStrokeFieldIO.h"

#include "tfdPixelRaster.h"
#include "tfdTensorArrays.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <map>

namespace tfd
{

std::string ReadRegionImage(vtkImageData* regions, int width, int height, Raster<int>& out)
{
  int dims[3];
  regions->GetDimensions(dims);
  if (dims[0] != width || dims[1] != height || dims[2] != 1)
  {
    return "the region image is " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
      " x " + std::to_string(dims[2]) + "; the reference image is " + std::to_string(width) +
      " x " + std::to_string(height);
  }
  vtkDataArray* labels = regions->GetPointData()->GetArray("RegionId");
  if (!labels || labels->GetNumberOfComponents() != 1 ||
    labels->GetNumberOfTuples() != static_cast<vtkIdType>(width) * height)
  {
    return "the region image has no one-component point array RegionId with one value per pixel";
  }
  out = Raster<int>(width, height, 1, 0);
  for (int j = 0; j < height; ++j)
  {
    for (int x = 0; x < width; ++x)
    {
      const double v = labels->GetComponent(static_cast<vtkIdType>(j) * width + x, 0);
      if (!(v >= 0.0) || v > 1e9 || v != std::floor(v))
      {
        return "RegionId must hold whole numbers >= 0 (pixel (" + std::to_string(x) + ", " +
          std::to_string(height - 1 - j) + "))";
      }
      out(x, height - 1 - j) = static_cast<int>(v);
    }
  }
  return "";
}

namespace
{
vtkDataArray* CellArray(vtkPolyData* data, const char* name, int components, std::string& why)
{
  vtkDataArray* a = data->GetCellData()->GetArray(name);
  if (!a || a->GetNumberOfComponents() != components ||
    a->GetNumberOfTuples() != data->GetNumberOfCells())
  {
    why = std::string("the splines have no cell array ") + name + " with " +
      std::to_string(components) + " component(s) per cell";
    return nullptr;
  }
  return a;
}
} // namespace

std::string ReadSplinePolyData(vtkPolyData* splines, std::vector<LineSingularitySpline>& out)
{
  out.clear();
  const vtkIdType n = splines->GetNumberOfCells();
  if (n == 0)
  {
    return "";
  }
  std::string why;
  vtkDataArray* region = CellArray(splines, "RegionId", 1, why);
  vtkDataArray* inward = region ? CellArray(splines, "InwardContinuous", 1, why) : nullptr;
  vtkDataArray* outward = inward ? CellArray(splines, "OutwardContinuous", 1, why) : nullptr;
  vtkDataArray* coefficients = outward ? CellArray(splines, "Coefficients", 8, why) : nullptr;
  if (!coefficients)
  {
    return why;
  }
  for (vtkIdType c = 0; c < n; ++c)
  {
    LineSingularitySpline s;
    const double r = region->GetComponent(c, 0);
    if (!(r >= 1.0) || r > 1e9)
    {
      return "spline " + std::to_string(c) + " has RegionId " + std::to_string(r) +
        "; regions are numbered from 1";
    }
    s.region = static_cast<int>(r);
    s.inwardContinuous = inward->GetComponent(c, 0) != 0.0;
    s.outwardContinuous = outward->GetComponent(c, 0) != 0.0;
    for (int k = 0; k < 8; ++k)
    {
      const double v = coefficients->GetComponent(c, k);
      if (!std::isfinite(v))
      {
        return "spline " + std::to_string(c) + " has a NaN or infinite coefficient";
      }
      s.coefficients[static_cast<std::size_t>(k / 2)][static_cast<std::size_t>(k % 2)] = v;
    }
    out.push_back(s);
  }
  return "";
}

std::string ReadStrokePolyData(vtkPolyData* strokes, vtkImageData* image,
  const Raster<int>& regions, std::vector<Stroke>& out, std::vector<int>& strokeRegions)
{
  out.clear();
  strokeRegions.clear();
  vtkCellArray* lines = strokes->GetLines();
  if (!lines || lines->GetNumberOfCells() == 0 || lines->GetNumberOfCells() != strokes->GetNumberOfCells())
  {
    return "the strokes must be polylines (and nothing else), at least one";
  }
  vtkDataArray* given = strokes->GetCellData()->GetArray("RegionId");
  if (given && given->GetNumberOfTuples() != strokes->GetNumberOfCells())
  {
    given = nullptr;
  }
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  vtkIdType cell = 0;
  for (lines->InitTraversal(); lines->GetNextCell(npts, ids); ++cell)
  {
    Stroke s;
    std::map<int, int> votes;
    for (vtkIdType k = 0; k < npts; ++k)
    {
      // A file's connectivity may name points it does not hold; VTK's reader does not check.
      if (ids[k] < 0 || ids[k] >= strokes->GetNumberOfPoints())
      {
        return "stroke " + std::to_string(cell) + " refers to point " + std::to_string(ids[k]) +
          ", which does not exist (the strokes have " +
          std::to_string(strokes->GetNumberOfPoints()) + " points)";
      }
      double xyz[3];
      strokes->GetPoint(ids[k], xyz);
      if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
      {
        return "stroke " + std::to_string(cell) + " has a NaN or infinite point";
      }
      const PixelPoint p = WorldToPixel(image, xyz);
      s.points.push_back(p);
      const int x = static_cast<int>(std::lround(p[0])), y = static_cast<int>(std::lround(p[1]));
      if (x >= 0 && y >= 0 && x < regions.width && y < regions.height && regions(x, y) > 0)
      {
        ++votes[regions(x, y)];
      }
    }
    int region = 0, best = 0;
    for (const auto& v : votes)
    {
      if (v.second > best)
      {
        best = v.second;
        region = v.first;
      }
    }
    if (given)
    {
      const double r = given->GetComponent(cell, 0);
      if (!(r >= 0.0) || r > 1e9)
      {
        return "stroke " + std::to_string(cell) + " has RegionId " + std::to_string(r) +
          "; a region label >= 0 is expected";
      }
      region = static_cast<int>(r);
    }
    out.push_back(s);
    strokeRegions.push_back(region);
  }
  return "";
}

vtkSmartPointer<vtkPolyData> StrokesToPolyData(
  vtkImageData* image, const std::vector<Stroke>& strokes, const std::vector<int>* strokeRegions)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (const Stroke& s : strokes)
  {
    lines->InsertNextCell(static_cast<int>(s.points.size()));
    for (const PixelPoint& p : s.points)
    {
      lines->InsertCellPoint(points->InsertNextPoint(PixelToWorld(image, p).data()));
    }
  }
  out->SetPoints(points);
  out->SetLines(lines);
  if (strokeRegions && strokeRegions->size() == strokes.size())
  {
    vtkNew<vtkIntArray> region;
    region->SetName("RegionId");
    for (int r : *strokeRegions)
    {
      region->InsertNextValue(r);
    }
    out->GetCellData()->AddArray(region);
  }
  return out;
}

bool WritePixelTensors(vtkImageData* output, int width, int height,
  const std::vector<SymmetricTensor>& tensors, bool turn)
{
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::vector<double> u(n), v(n);
  std::vector<SymmetricTensor> base(n);
  for (int y = 0; y < height; ++y)
  {
    const std::size_t j = static_cast<std::size_t>(height - 1 - y) * width;
    for (int x = 0; x < width; ++x)
    {
      const SymmetricTensor& given = tensors[static_cast<std::size_t>(y) * width + x];
      const SymmetricTensor t = turn ? TurnQuarter(given) : given;
      const std::complex<double> w = Deviator(t);
      u[j + x] = w.real();
      v[j + x] = -w.imag(); // y flips
      base[j + x] = IsotropicTensor(IsotropicPart(t));
    }
  }
  return AddTensorFieldArrays(
    output->GetPointData(), static_cast<vtkIdType>(n), u.data(), v.data(), base.data());
}

void WritePixelValues(
  vtkImageData* output, int width, int height, const std::vector<double>& values, const char* name)
{
  Raster<double> r(width, height, 1);
  r.data = values;
  output->GetPointData()->AddArray(RasterToPointArray(r, name));
}

} // namespace tfd
