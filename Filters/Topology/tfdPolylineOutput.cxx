#include "tfdPolylineOutput.h"

#include "tfdTensorArrays.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"

namespace tfd
{

void WritePolylines(const std::vector<PolylineRecord>& records, bool withBackward,
  vtkPolyData* output, PolylineArrays* recycle)
{
  PolylineArrays local;
  PolylineArrays& big = recycle ? *recycle : local;
  // Sizes first, then every array written in place.
  vtkIdType lines = 0, total = 0;
  for (const PolylineRecord& r : records)
  {
    const vtkIdType n = static_cast<vtkIdType>(r.points->size()) / r.dimension;
    if (n >= 2)
    {
      ++lines;
      total += n;
    }
  }
  output->Initialize(); // releases the previous output's arrays, so they can be reused
  vtkDoubleArray* coordinates = RecycledArray(big.points);
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(total);
  double* xyz = coordinates->GetPointer(0);
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  vtkIdTypeArray* offsets = RecycledArray(big.offsets);
  offsets->SetNumberOfValues(lines + 1);
  vtkIdTypeArray* connectivity = RecycledArray(big.connectivity);
  connectivity->SetNumberOfValues(total);
  vtkNew<vtkIdTypeArray> seed;
  seed->SetName("SeedPointId");
  seed->SetNumberOfValues(lines);
  vtkNew<vtkIntArray> family;
  family->SetName("Family");
  family->SetNumberOfValues(lines);
  vtkNew<vtkIntArray> end;
  end->SetName("Termination");
  end->SetNumberOfValues(lines);
  vtkNew<vtkStringArray> endName;
  endName->SetName("TerminationName");
  endName->SetNumberOfValues(lines);
  vtkNew<vtkIntArray> backEnd;
  backEnd->SetName("TerminationBackward");
  backEnd->SetNumberOfValues(lines);
  // Where each line starts (a prefix sum), then the lines copied in parallel.
  std::vector<const PolylineRecord*> kept;
  kept.reserve(lines);
  vtkIdType at = 0;
  for (const PolylineRecord& r : records)
  {
    const vtkIdType n = static_cast<vtkIdType>(r.points->size()) / r.dimension;
    if (n >= 2)
    {
      offsets->SetValue(static_cast<vtkIdType>(kept.size()), at);
      at += n;
      kept.push_back(&r);
    }
  }
  vtkIdType* offset = offsets->GetPointer(0);
  vtkIdType* ids = connectivity->GetPointer(0);
  vtkSMPTools::For(0, lines, [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType line = first; line < last; ++line)
    {
      const PolylineRecord& r = *kept[line];
      const std::vector<double>& from = *r.points;
      const int d = r.dimension;
      const vtkIdType n = static_cast<vtkIdType>(from.size()) / d;
      for (vtkIdType k = 0, p = offset[line]; k < n; ++k, ++p)
      {
        xyz[3 * p] = from[d * k];
        xyz[3 * p + 1] = from[d * k + 1];
        xyz[3 * p + 2] = d == 3 ? from[d * k + 2] : 0.0;
        ids[p] = p;
      }
      seed->SetValue(line, r.seed);
      family->SetValue(line, static_cast<int>(r.family));
      end->SetValue(line, static_cast<int>(r.end));
      backEnd->SetValue(line, static_cast<int>(r.backEnd));
    }
  });
  for (vtkIdType line = 0; line < lines; ++line)
  {
    endName->SetValue(line, TerminationName(kept[line]->end)); // strings: serially
  }
  offsets->SetValue(lines, total);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetLines(cells);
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
