// Builds a one-element design through the installed headers and checks one sampled tensor.
#include <tfdDesign.h>
#include <tfdDesignField.h>

#include <DesignElement.h>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <cmath>
#include <cstdio>

int main()
{
  vtkNew<tfdDesign> design;
  design->SetBounds(-1, 1, -1, 1);
  design->SetResolution(3, 3);
  design->SetDecay(0.0);
  design->AddElement("wedge", 0.0, 0.0);
  vtkNew<tfdDesignField> field;
  field->SetDesign(design);
  field->Update();
  vtkImageData* image = vtkImageData::SafeDownCast(field->GetOutput());
  double t[9];
  image->GetPointData()->GetTensors()->GetTuple(5, t); // point (1, 0): T = [[1, 0], [0, -1]]
  const bool ok = image->GetNumberOfPoints() == 9 && std::abs(t[0] - 1.0) < 1e-15 &&
    std::abs(t[4] + 1.0) < 1e-15 && tfd::MaximumOrder == 64;
  std::printf("consumer: %s\n", ok ? "ok" : "wrong tensor");
  return ok ? 0 : 1;
}
