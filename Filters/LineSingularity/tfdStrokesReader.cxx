#include "tfdStrokesReader.h"

#include "tfdStrokeFieldIO.h"

#include "FileHead.h"
#include "Error.h"
#include "StrokesFile.h"

#include "vtkImageData.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(tfdStrokesReader);

tfdStrokesReader::tfdStrokesReader()
{
  this->SetNumberOfInputPorts(0);
}

tfdStrokesReader::~tfdStrokesReader()
{
  this->SetFileName(nullptr);
}

int tfdStrokesReader::CanReadFile(const char* fileName)
{
  return fileName && tfd::FileHeadContains(fileName, "\"strokes\"") ? 1 : 0;
}

int tfdStrokesReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "no strokes file: set FileName");
    return 0;
  }
  tfd::StrokesDocument document;
  try
  {
    document = tfd::ReadStrokesFile(this->FileName);
  }
  catch (const tfd::Error& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  // The image the strokes were drawn on, as far as their placement needs it.
  vtkNew<vtkImageData> image;
  image->SetExtent(0, 0, 0, std::max(this->ImageHeight, 1) - 1, 0, 0);
  output->ShallowCopy(tfd::StrokesToPolyData(image, document.strokes, nullptr));
  return 1;
}

void tfdStrokesReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ImageHeight: " << this->ImageHeight << "\n";
}
