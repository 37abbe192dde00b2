#include "tfdPolylineOutput.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

namespace tfd
{

void WritePolylines(
  const std::vector<PolylineRecord>& records, bool withBackward, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdTypeArray> seed;
  seed->SetName("SeedPointId");
  vtkNew<vtkIntArray> family;
  family->SetName("Family");
  vtkNew<vtkIntArray> end;
  end->SetName("Termination");
  vtkNew<vtkStringArray> endName;
  endName->SetName("TerminationName");
  vtkNew<vtkIntArray> backEnd;
  backEnd->SetName("TerminationBackward");
  for (const PolylineRecord& r : records)
  {
    const std::vector<double>& xy = r.trace->xy;
    const vtkIdType n = static_cast<vtkIdType>(xy.size() / 2);
    if (n < 2)
    {
      continue;
    }
    lines->InsertNextCell(n);
    for (vtkIdType k = 0; k < n; ++k)
    {
      lines->InsertCellPoint(points->InsertNextPoint(xy[2 * k], xy[2 * k + 1], 0.0));
    }
    seed->InsertNextValue(r.seed);
    family->InsertNextValue(static_cast<int>(r.family));
    end->InsertNextValue(static_cast<int>(r.end));
    endName->InsertNextValue(TerminationName(r.end));
    backEnd->InsertNextValue(static_cast<int>(r.backEnd));
  }
  output->Initialize();
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(seed);
  output->GetCellData()->AddArray(family);
  output->GetCellData()->AddArray(end);
  output->GetCellData()->AddArray(endName);
  if (withBackward)
  {
    output->GetCellData()->AddArray(backEnd);
  }
}

} // namespace tfd
