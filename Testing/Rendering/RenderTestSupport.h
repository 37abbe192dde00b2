// RenderTestSupport: what the rendering tests share: the frame buffer read back without a new
// render, and the comparison with a committed baseline image.
#ifndef tfd_Testing_RenderTestSupport_h
#define tfd_Testing_RenderTestSupport_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkTesting.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace tfdtest
{

/// The red channel of window's back buffer over divisor, rows from the bottom. No render: one
/// would advance an IBFV animation.
inline std::vector<double> FrameBufferRed(vtkRenderWindow* window, double divisor)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->SetInputBufferTypeToRGB();
  grab->Update();
  vtkDataArray* rgb = grab->GetOutput()->GetPointData()->GetScalars();
  std::vector<double> g(rgb->GetNumberOfTuples());
  for (vtkIdType k = 0; k < rgb->GetNumberOfTuples(); ++k)
  {
    g[k] = rgb->GetComponent(k, 0) / divisor;
  }
  return g;
}

/// Compares against Testing/Data/Baselines/<name>.png; a failure leaves the rendered image in the
/// build's Testing/Temporary for a look (or to become the new baseline).
template <typename Compare>
void ExpectBaseline(const char* name, Compare compare)
{
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-V");
  testing->AddArgument((std::string(TFD_BASELINE_DIR) + "/" + name + ".png").c_str());
  testing->AddArgument("-T");
  testing->AddArgument(TFD_TEMPORARY_DIR);
  std::ostringstream log;
  EXPECT_EQ(compare(testing.Get(), log), vtkTesting::PASSED) << log.str();
}

} // namespace tfdtest

#endif
