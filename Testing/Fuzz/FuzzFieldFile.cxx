// Fuzz target: the field files TFD writes and reads back (`tfd field` and `tfd strokes` write
// them; `tfd topology`, `edit` and `render` and the stroke-field filters read them): VTK XML image
// data (.vti) or poly data (.vtp), read by VTK's XML reader as Applications/tfd/FieldIO.cxx reads
// them, then TFD's own input checks (tfdTensorFieldInput, tfdPlanarDomain, tfdTensorArrays), the
// degenerate points of an accepted field, and the stroke-field readers (tfdPixelRaster,
// tfdStrokeFieldIO) of reference and region images, spline poly data and stroke poly data.
// VTK's parser is not TFD's code; what it rejects ends the input, what it accepts TFD must check.
#include "tfdXMLFieldCheck.h"
#include "FuzzTarget.h"

#include "DegeneratePoints.h"
#include "tfdPixelRaster.h"
#include "tfdStrokeFieldIO.h"
#include "tfdTensorArrays.h"
#include "tfdTensorFieldInput.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLPolyDataReader.h"

#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
// The harness bounds the work per input: degenerate points only on fields of up to 4096 points.
constexpr vtkIdType MaximumTopologyPoints = 4096;

// What the tfd command reads: the data set, or null where VTK reported an error or read nothing
// (ReadField's "cannot read field" and "has no points").
vtkSmartPointer<vtkDataSet> Read(const std::string& text)
{
  static const bool quiet = [] {
    // VTK's error text for every rejected input would drown the fuzzer's own output; one
    // thread keeps a finding reproducible.
    vtkObject::GlobalWarningDisplayOff();
    vtkSMPTools::Initialize(1);
    return true;
  }();
  (void)quiet;
  std::istringstream xml(text);
  if (!tfd::XMLFieldProblem(xml).empty())
  {
    return nullptr; // what tfd's ReadField refuses before VTK's readers see it
  }
  vtkSmartPointer<vtkXMLReader> reader;
  if (text.find("ImageData") != std::string::npos)
  {
    reader = vtkSmartPointer<vtkXMLImageDataReader>::New();
  }
  else
  {
    reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  }
  bool failed = false;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&failed);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* flag, void*) { *static_cast<bool*>(flag) = true; });
  reader->AddObserver(vtkCommand::ErrorEvent, onError);
  reader->ReadFromInputStringOn();
  reader->SetInputString(text);
  reader->Update();
  auto data = vtkSmartPointer<vtkDataSet>(vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0)));
  if (failed || reader->GetErrorCode() != 0 || !data || data->GetNumberOfPoints() == 0)
  {
    return nullptr;
  }
  return data;
}

void CheckField(vtkDataSet* data)
{
  vtkDataArray* tensors = data->GetPointData()->GetTensors();
  if (!tensors)
  {
    tensors = data->GetPointData()->GetArray(tfd::arrays::Tensors);
  }
  tfd::TensorFieldInput field;
  if (!tfd::ReadTensorFieldInput(data, tensors, field).empty())
  {
    return;
  }
  std::vector<tfd::SymmetricTensor> planar;
  std::string why;
  tfd::fuzz::Check(tfd::ReadPlanarTensors(tensors, planar, why),
    "ReadPlanarTensors rejects tensors that ReadTensorFieldInput accepted");
  if (field.domain.numberOfPoints <= MaximumTopologyPoints)
  {
    tfd::FindDegeneratePoints(field.mesh, field.u.data(), field.v.data());
  }
}

void CheckStrokeInputs(vtkDataSet* data)
{
  if (auto* image = vtkImageData::SafeDownCast(data))
  {
    // As tfdStrokeFieldAlgorithm does: the reference image gives the size the region image must
    // have. Here one image is both.
    tfd::Raster<float> pixels;
    if (tfd::ImageToRaster(image, nullptr, pixels).empty())
    {
      tfd::Raster<int> regions;
      tfd::ReadRegionImage(image, pixels.width, pixels.height, regions);
    }
    return;
  }
  auto* poly = vtkPolyData::SafeDownCast(data);
  if (!poly)
  {
    return;
  }
  std::vector<tfd::LineSingularitySpline> splines;
  tfd::ReadSplinePolyData(poly, splines);
  // Strokes are read in the frame of the reference image: a 16 x 16 one, region 1 on its left.
  vtkNew<vtkImageData> image;
  image->SetDimensions(16, 16, 1);
  tfd::Raster<int> regions(16, 16, 1, 0);
  for (int y = 0; y < 16; ++y)
  {
    for (int x = 0; x < 8; ++x)
    {
      regions(x, y) = 1;
    }
  }
  std::vector<tfd::Stroke> strokes;
  std::vector<int> strokeRegions;
  tfd::ReadStrokePolyData(poly, image, regions, strokes, strokeRegions);
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  tfd::fuzz::Run([&] {
    const vtkSmartPointer<vtkDataSet> field = Read(text);
    if (!field)
    {
      return;
    }
    CheckField(field);
    CheckStrokeInputs(field);
  });
  return 0;
}
