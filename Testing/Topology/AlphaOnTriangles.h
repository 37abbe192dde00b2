// AlphaOnTriangles: alpha(T) of paper 1 (VI-B3), the vector field (Re w, Im w, 0), on exactly the
// triangles tfd uses, as the vtkUnstructuredGrid that vtkVectorFieldTopology reads: the peer of
// the topology tests and benchmarks.
#ifndef tfd_Testing_AlphaOnTriangles_h
#define tfd_Testing_AlphaOnTriangles_h

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

namespace tfdtest
{

// An image's cells are split as tfd splits them; a mesh keeps its triangles.
inline vtkSmartPointer<vtkUnstructuredGrid> AlphaOnTriangles(vtkDataSet* field)
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> alpha;
  alpha->SetName("alpha");
  alpha->SetNumberOfComponents(3);
  vtkDataArray* t = field->GetPointData()->GetTensors();
  for (vtkIdType k = 0; k < field->GetNumberOfPoints(); ++k)
  {
    pts->InsertNextPoint(field->GetPoint(k));
    double v[9];
    t->GetTuple(k, v);
    alpha->InsertNextTuple3(0.5 * (v[0] - v[4]), v[1], 0.0);
  }
  ug->SetPoints(pts);
  if (auto* image = vtkImageData::SafeDownCast(field))
  {
    int dims[3];
    image->GetDimensions(dims);
    ug->Allocate(2 * (dims[0] - 1) * (dims[1] - 1));
    for (int j = 0; j + 1 < dims[1]; ++j)
    {
      for (int i = 0; i + 1 < dims[0]; ++i)
      {
        const vtkIdType a = j * dims[0] + i, b = a + 1, c = a + dims[0] + 1, d = a + dims[0];
        const vtkIdType t1[3] = { a, b, c }, t2[3] = { a, c, d };
        ug->InsertNextCell(VTK_TRIANGLE, 3, t1);
        ug->InsertNextCell(VTK_TRIANGLE, 3, t2);
      }
    }
  }
  else
  {
    auto* mesh = vtkPolyData::SafeDownCast(field);
    vtkIdType npts;
    const vtkIdType* ids;
    ug->Allocate(mesh->GetNumberOfPolys());
    for (mesh->GetPolys()->InitTraversal(); mesh->GetPolys()->GetNextCell(npts, ids);)
    {
      ug->InsertNextCell(VTK_TRIANGLE, npts, ids);
    }
  }
  ug->GetPointData()->SetVectors(alpha);
  return ug;
}

} // namespace tfdtest

#endif
