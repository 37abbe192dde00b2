#include "tfdOFFReader.h"

#include "Error.h"
#include "OffFile.h"

#include "tfdSurfaceFieldIO.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(tfdOFFReader);

tfdOFFReader::tfdOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

tfdOFFReader::~tfdOFFReader()
{
  this->SetFileName(nullptr);
}

int tfdOFFReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("no file name");
    return 0;
  }
  tfd::TriangleSoup soup;
  try
  {
    soup = tfd::ReadOffFile(this->FileName);
  }
  catch (const tfd::Error& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  output->ShallowCopy(tfd::TrianglePolyData(soup.xyz, soup.triangles));
  return 1;
}

void tfdOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
