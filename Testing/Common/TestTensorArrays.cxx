// tfd::UseSinglePrecisionDerivedArrays: the derived arrays become floats holding the doubles
// rounded, the active vectors stay active, and Tensors and the caller's own arrays are untouched.
// tfd::AddTensorFieldArrays: the ranges it caches in the arrays are the ones VTK computes.
#include "tfdTensorArrays.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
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

namespace
{
// A fresh array with the values of `array` and nothing cached: VTK computes its ranges itself.
vtkNew<vtkDoubleArray> Uncached(vtkDoubleArray* array)
{
  vtkNew<vtkDoubleArray> copy;
  copy->SetNumberOfComponents(array->GetNumberOfComponents());
  copy->SetNumberOfTuples(array->GetNumberOfTuples());
  std::copy(array->GetPointer(0), array->GetPointer(0) + array->GetNumberOfValues(),
    copy->GetPointer(0));
  return copy;
}
} // namespace

// ParaView asks every array for the range of each component and of its L2 norm, finite or not,
// after every update; AddTensorFieldArrays gathers them while writing the values. They must be
// VTK's own figures, bit for bit, also when recycled arrays get new values, and they must be
// what GetRange answers without reading the values again.
TEST(TensorArrays, CachedRangesAreVTKs)
{
  const vtkIdType n = 5000;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  std::vector<double> u(n), v(n);
  std::vector<tfd::SymmetricTensor> base(n);
  tfd::TensorFieldArrays recycle;
  for (int run = 0; run < 2; ++run)
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      u[k] = value(random) * (run + 1);
      v[k] = value(random);
      base[k] = { value(random), value(random), value(random) };
    }
    u[17] = v[17] = 0.0; // a degenerate point of the deviator: zero eigenvectors
    vtkNew<vtkPointData> pd;
    ASSERT_TRUE(tfd::AddTensorFieldArrays(
      pd, n, u.data(), v.data(), run == 0 ? nullptr : base.data(), &recycle));
    for (const char* name : { tfd::arrays::Tensors, tfd::arrays::MajorEigenvector,
           tfd::arrays::MinorEigenvector, tfd::arrays::Anisotropy })
    {
      auto* array = vtkDoubleArray::SafeDownCast(pd->GetArray(name));
      ASSERT_NE(array, nullptr) << name;
      vtkNew<vtkDoubleArray> fresh = Uncached(array);
      std::vector<double> cached;
      for (int c = -1; c < array->GetNumberOfComponents(); ++c)
      {
        double ours[2], vtk[2], oursFinite[2], vtkFinite[2];
        array->GetRange(ours, c);
        array->GetFiniteRange(oursFinite, c);
        fresh->GetRange(vtk, c);
        fresh->GetFiniteRange(vtkFinite, c);
        EXPECT_EQ(ours[0], vtk[0]) << name << " run " << run << " component " << c;
        EXPECT_EQ(ours[1], vtk[1]) << name << " run " << run << " component " << c;
        EXPECT_EQ(oursFinite[0], vtkFinite[0]) << name << " component " << c;
        EXPECT_EQ(oursFinite[1], vtkFinite[1]) << name << " component " << c;
        EXPECT_LT(vtk[0], vtk[1] + 1.0) << name << " component " << c; // a range was computed
        cached.insert(cached.end(), { ours[0], ours[1] });
      }
      // The answers come from the cache: values changed behind VTK's back do not change them.
      std::fill(array->GetPointer(0), array->GetPointer(0) + array->GetNumberOfValues(), 1e9);
      for (int c = -1; c < array->GetNumberOfComponents(); ++c)
      {
        double range[2];
        array->GetRange(range, c);
        EXPECT_EQ(range[0], cached[2 * (c + 1)]) << name << " component " << c;
        EXPECT_EQ(range[1], cached[2 * (c + 1) + 1]) << name << " component " << c;
      }
    }
  }
}
