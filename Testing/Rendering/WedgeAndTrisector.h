// WedgeAndTrisector: the design the IBFV tests draw, on the CPU (TestIBFVImage) and with OpenGL
// (TestIBFVMapper), so that both pictures are of the same field.
#ifndef tfd_Testing_WedgeAndTrisector_h
#define tfd_Testing_WedgeAndTrisector_h

#include "tfdDesign.h"

#include "vtkSmartPointer.h"

namespace tfdtest
{

// A wedge and a trisector on an 81 x 81 grid over [-1, 1]^2.
inline vtkSmartPointer<tfdDesign> WedgeAndTrisector()
{
  auto design = vtkSmartPointer<tfdDesign>::New();
  design->SetBounds(-1.0, 1.0, -1.0, 1.0);
  design->SetResolution(81, 81);
  design->SetDecay(1.0);
  design->AddElement("wedge", -0.4, 0.1);
  design->AddElement("trisector", 0.45, -0.1);
  return design;
}

} // namespace tfdtest

#endif
