// tfd::UseSinglePrecisionDerivedArrays: the derived arrays become floats holding the doubles
// rounded, the active vectors stay active, and Tensors and the caller's own arrays are untouched.
#include "tfdTensorArrays.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

TEST(TensorArrays, DerivedArraysBecomeSinglePrecision)
{
  const vtkIdType n = 1000;
  std::vector<double> u(n), v(n);
  for (vtkIdType k = 0; k < n; ++k)
  {
    u[k] = std::cos(0.37 * k) / 3.0;
    v[k] = std::sin(0.11 * k) / 7.0;
  }
  vtkNew<vtkPointData> pd;
  ASSERT_TRUE(tfd::AddTensorFieldArrays(pd, n, u.data(), v.data(), nullptr));
  vtkNew<vtkDoubleArray> other;
  other->SetName("Other");
  other->InsertNextValue(0.1);
  pd->AddArray(other);
  vtkNew<vtkPointData> doubles;
  doubles->DeepCopy(pd);
  vtkDataArray* tensors = pd->GetTensors();

  tfd::UseSinglePrecisionDerivedArrays(pd);
  EXPECT_EQ(pd->GetNumberOfArrays(), doubles->GetNumberOfArrays());
  EXPECT_EQ(pd->GetTensors(), tensors);
  EXPECT_EQ(pd->GetArray("Other"), other.GetPointer());
  ASSERT_NE(pd->GetVectors(), nullptr);
  EXPECT_STREQ(pd->GetVectors()->GetName(), tfd::arrays::MajorEigenvector);
  for (const char* name :
    { tfd::arrays::MajorEigenvector, tfd::arrays::MinorEigenvector, tfd::arrays::Anisotropy })
  {
    auto* floats = vtkFloatArray::SafeDownCast(pd->GetArray(name));
    auto* original = vtkDoubleArray::SafeDownCast(doubles->GetArray(name));
    ASSERT_NE(floats, nullptr) << name;
    ASSERT_NE(original, nullptr) << name;
    ASSERT_EQ(floats->GetNumberOfValues(), original->GetNumberOfValues()) << name;
    ASSERT_EQ(floats->GetNumberOfComponents(), original->GetNumberOfComponents()) << name;
    for (vtkIdType k = 0; k < floats->GetNumberOfValues(); ++k)
    {
      ASSERT_EQ(floats->GetValue(k), static_cast<float>(original->GetValue(k))) << name << " " << k;
    }
  }

  tfd::UseSinglePrecisionDerivedArrays(pd); // floats already: nothing to do
  EXPECT_STREQ(pd->GetVectors()->GetName(), tfd::arrays::MajorEigenvector);
}
