#include "tfdDesignReader.h"

#include "tfdDesign.h"

#include "FileHead.h"

#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <iterator>
#include <string>

vtkStandardNewMacro(tfdDesignReader);

tfdDesignReader::tfdDesignReader()
{
  vtkNew<tfdDesign> design;
  this->SetDesign(design);
}

tfdDesignReader::~tfdDesignReader()
{
  this->SetFileName(nullptr);
}

int tfdDesignReader::CanReadFile(const char* fileName)
{
  return fileName && tfd::FileHeadContains(fileName, "tfd-design") ? 1 : 0;
}

int tfdDesignReader::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "no design file: set FileName");
    return 0;
  }
  // Read here, not when the name is set, so that an edited file is read again on the next
  // update; the design's modification is older than this pass's information, so the pipeline
  // does not run again for it.
  tfdDesign* design = this->GetDesign();
  if (!design->ReadFile(this->FileName))
  {
    vtkErrorMacro(<< design->GetLastError());
    return 0;
  }
  if (this->Resolution[0] != 0 || this->Resolution[1] != 0)
  {
    if (this->Resolution[0] < 2 || this->Resolution[1] < 2)
    {
      vtkErrorMacro(<< "Resolution " << this->Resolution[0] << " " << this->Resolution[1]
                    << ": each must be at least 2 (or both 0 for the design's own grid)");
      return 0;
    }
    design->SetResolution(this->Resolution[0], this->Resolution[1]);
  }
  return this->Superclass::RequestInformation(request, inputVector, outputVector);
}

void tfdDesignReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Resolution: " << this->Resolution[0] << " " << this->Resolution[1] << "\n";
}
