#include "tfdSurfaceFieldIO.h"

#include "Error.h"
#include "tfdTensorArrays.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <atomic>
#include <cmath>

namespace tfd
{

bool IsSurface(vtkDataSet* input)
{
  auto* poly = vtkPolyData::SafeDownCast(input);
  if (!poly || poly->GetNumberOfPoints() == 0)
  {
    return false;
  }
  double bounds[6];
  poly->GetPoints()->GetBounds(bounds);
  return bounds[5] > bounds[4];
}

std::string ReadSurfaceMesh(vtkPolyData* input, SurfaceMesh& mesh)
{
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return "the surface has no points";
  }
  const vtkIdType others =
    input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfStrips();
  if (others > 0)
  {
    return "the surface has " + std::to_string(others) +
      " vertex, line or strip cells; surfaces must be made of triangles (vtkTriangleFilter "
      "makes them)";
  }
  std::vector<double> xyz(static_cast<std::size_t>(3 * input->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    input->GetPoint(p, &xyz[3 * p]);
  }
  std::vector<SurfaceMesh::Id> triangles;
  triangles.reserve(static_cast<std::size_t>(3 * input->GetNumberOfPolys()));
  auto iterator = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  vtkIdType cell = 0;
  for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal(); iterator->GoToNextCell(), ++cell)
  {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    iterator->GetCurrentCell(size, ids);
    if (size != 3)
    {
      return "cell " + std::to_string(cell) + " has " + std::to_string(size) +
        " corners; surfaces must be made of triangles (vtkTriangleFilter makes them)";
    }
    triangles.insert(triangles.end(), ids, ids + 3);
  }
  try
  {
    mesh = SurfaceMesh::FromTriangles(std::move(xyz), std::move(triangles));
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return "";
}

std::string ReadSurfaceField(vtkDataArray* tensors, const SurfaceMesh& mesh, SurfaceField& field)
{
  if (!tensors)
  {
    return "the surface has no tensor array";
  }
  const int nc = tensors->GetNumberOfComponents();
  const std::string name = tensors->GetName() ? tensors->GetName() : "";
  if (nc != 9 && nc != 6)
  {
    return "tensor array '" + name + "' has " + std::to_string(nc) +
      " components; expected 9 (3x3 row major) or 6 (XX, YY, ZZ, XY, YZ, XZ)";
  }
  const vtkIdType n = mesh.NumberOfPoints();
  if (tensors->GetNumberOfTuples() != n)
  {
    return "tensor array '" + name + "' has " + std::to_string(tensors->GetNumberOfTuples()) +
      " tuples for " + std::to_string(n) + " points";
  }
  field.u.resize(static_cast<std::size_t>(n));
  field.v.resize(static_cast<std::size_t>(n));
  field.mu.resize(static_cast<std::size_t>(n));
  std::atomic<vtkIdType> bad(n);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    double t[9], full[9];
    for (vtkIdType p = begin; p < end; ++p)
    {
      tensors->GetTuple(p, t);
      if (nc == 6) // XX, YY, ZZ, XY, YZ, XZ
      {
        const double s[9] = { t[0], t[3], t[5], t[3], t[1], t[4], t[5], t[4], t[2] };
        std::copy(s, s + 9, full);
      }
      else
      {
        std::copy(t, t + 9, full);
      }
      bool finite = true;
      for (double value : full)
      {
        finite = finite && std::isfinite(value);
      }
      if (!finite)
      {
        vtkIdType seen = bad.load();
        while (p < seen && !bad.compare_exchange_weak(seen, p))
        {
        }
        continue;
      }
      const std::complex<double> w = mesh.ToFrame(p, full);
      field.u[p] = w.real();
      field.v[p] = w.imag();
      // Half the tangent trace: the frame's xx + yy over two.
      const auto& x = mesh.FrameX(p);
      const auto y = mesh.FrameY(p);
      double trace = 0.0;
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          trace += (x[r] * x[c] + y[r] * y[c]) * full[3 * r + c];
        }
      }
      field.mu[p] = 0.5 * trace;
    }
  });
  if (bad.load() < n)
  {
    return "tensor array '" + name + "' has a value that is not finite at point " +
      std::to_string(bad.load());
  }
  return "";
}

std::string ReadSurfaceFieldInput(
  vtkPolyData* surface, vtkDataArray* tensors, SurfaceFieldInput& input)
{
  vtkObject* points = surface ? surface->GetPoints() : nullptr;
  vtkObject* polys = surface ? surface->GetPolys() : nullptr;
  const bool same = input.mesh && points == input.points && polys == input.polys &&
    points->GetMTime() == input.pointsTime && polys->GetMTime() == input.polysTime;
  if (!same)
  {
    input.transport.reset();
    input.mesh.reset();
    auto mesh = std::make_unique<SurfaceMesh>();
    const std::string why = ReadSurfaceMesh(surface, *mesh);
    if (!why.empty())
    {
      return why;
    }
    input.mesh = std::move(mesh);
    input.transport = std::make_unique<SurfaceTransport>(*input.mesh);
    input.points = points;
    input.polys = polys;
    input.pointsTime = points->GetMTime();
    input.polysTime = polys->GetMTime();
  }
  return ReadSurfaceField(tensors, *input.mesh, input.field);
}

vtkSmartPointer<vtkPolyData> TrianglePolyData(
  const std::vector<double>& xyz, const std::vector<SurfaceMesh::Id>& triangles)
{
  const vtkIdType np = static_cast<vtkIdType>(xyz.size() / 3);
  const vtkIdType nt = static_cast<vtkIdType>(triangles.size() / 3);
  auto output = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(np);
  std::copy(xyz.begin(), xyz.end(), coordinates->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  output->SetPoints(points);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(nt + 1);
  for (vtkIdType t = 0; t <= nt; ++t)
  {
    offsets->SetValue(t, 3 * t);
  }
  connectivity->SetNumberOfTuples(3 * nt);
  std::copy(triangles.begin(), triangles.end(), connectivity->GetPointer(0));
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  output->SetPolys(polys);
  return output;
}

bool AddSurfaceFieldArrays(vtkPolyData* output, const SurfaceMesh& mesh, const SurfaceField& field)
{
  const vtkIdType n = mesh.NumberOfPoints();
  const auto make = [n](const char* name, int components) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name);
    a->SetNumberOfComponents(components);
    a->SetNumberOfTuples(n);
    return a;
  };
  auto tensors = make(arrays::Tensors, 9), normals = make(arrays::Normals, 3),
       major = make(arrays::MajorEigenvector, 3), minor = make(arrays::MinorEigenvector, 3),
       anisotropy = make(arrays::Anisotropy, 1);
  std::atomic<bool> finite(true);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType p = begin; p < end; ++p)
    {
      const std::complex<double> w(field.u[p], field.v[p]);
      const double mu = field.mu.empty() ? 0.0 : field.mu[p];
      double* t = tensors->GetPointer(9 * p);
      mesh.FromFrame(p, w, mu, t);
      const auto& normal = mesh.VertexNormal(p);
      std::copy(normal.begin(), normal.end(), normals->GetPointer(3 * p));
      const double rho = std::abs(w);
      double* a = major->GetPointer(3 * p);
      double* b = minor->GetPointer(3 * p);
      if (rho > 0.0)
      {
        const double theta = 0.5 * std::arg(w);
        const auto e1 = mesh.Direction(p, theta), e2 = mesh.Direction(p, theta + 1.5707963267948966);
        std::copy(e1.begin(), e1.end(), a);
        std::copy(e2.begin(), e2.end(), b);
      }
      else
      {
        std::fill(a, a + 3, 0.0);
        std::fill(b, b + 3, 0.0);
      }
      anisotropy->SetValue(p, 2.0 * rho);
      if (!std::isfinite(rho) || !std::isfinite(mu))
      {
        finite = false;
      }
    }
  });
  if (!finite)
  {
    return false;
  }
  auto* pd = output->GetPointData();
  pd->SetTensors(tensors);
  pd->SetNormals(normals);
  pd->SetVectors(major);
  pd->AddArray(minor);
  pd->AddArray(anisotropy);
  return true;
}

}
