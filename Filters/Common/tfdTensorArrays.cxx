#include "tfdTensorArrays.h"

#include "LargeBuffer.h"
#include "Parallel.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkInformationInformationVectorKey.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>

namespace tfd
{

namespace
{
// Calls f(k, xx, xy, yy) for every tuple, in parallel; reads double arrays directly. Returns false
// and says why for a wrong component count or a non-finite value.
template <typename F>
bool ForEachPlanarTensor(vtkDataArray* array, std::string& why, F f)
{
  const int nc = array->GetNumberOfComponents();
  const std::string name = array->GetName() ? array->GetName() : "";
  if (nc != 9 && nc != 6)
  {
    why = "tensor array '" + name + "' has " + std::to_string(nc) +
      " components; expected 9 (3x3 row major) or 6 (XX, YY, ZZ, XY, YZ, XZ)";
    return false;
  }
  // In-plane entries: 9 components xx = 0, xy = (1 + 3) / 2, yy = 4; 6 components xx = 0,
  // xy = 3, yy = 1 (index 3 read twice, so the same average serves both layouts).
  const int ixx = 0, iyy = nc == 9 ? 4 : 1, ixy = nc == 9 ? 1 : 3, iyx = 3;
  const vtkIdType n = array->GetNumberOfTuples();
  std::atomic<vtkIdType> bad(n);
  // The raw pointer once: GetPointer marks the array modified, which is a global atomic.
  auto* doubleArray = vtkDoubleArray::FastDownCast(array);
  const double* doubles = doubleArray ? doubleArray->GetPointer(0) : nullptr;
  // The core's threads, not vtkSMPTools: ParaView's VTK has no threaded SMP backend.
  ParallelFor(0, n, [&](std::int64_t begin, std::int64_t end) {
    double buffer[9];
    for (vtkIdType k = begin; k < end; ++k)
    {
      const double* t = doubles ? doubles + k * nc : buffer;
      if (!doubles)
      {
        array->GetTuple(k, buffer);
      }
      // One check of the sum first (NaN and infinity propagate); the exact per-component check
      // only when it fails.
      double sum = 0.0;
      for (int c = 0; c < nc; ++c)
      {
        sum += t[c];
      }
      bool finite = std::isfinite(sum);
      if (!finite) // an overflowing sum of finite values is still fine
      {
        finite = true;
        for (int c = 0; c < nc; ++c)
        {
          finite = finite && std::isfinite(t[c]);
        }
      }
      if (!finite)
      {
        vtkIdType seen = bad.load();
        while (k < seen && !bad.compare_exchange_weak(seen, k))
        {
        }
      }
      f(k, t[ixx], 0.5 * (t[ixy] + t[iyx]), t[iyy]);
    }
  });
  if (bad < n)
  {
    why = "tensor array '" + name + "' holds a NaN or infinite value (tuple " +
      std::to_string(bad.load()) + ")";
    return false;
  }
  return true;
}
} // namespace

bool ReadPlanarTensors(vtkDataArray* array, std::vector<SymmetricTensor>& tensors, std::string& why)
{
  tensors.resize(array->GetNumberOfTuples());
  return ForEachPlanarTensor(array, why, [&](vtkIdType k, double xx, double xy, double yy) {
    tensors[k] = { xx, xy, yy };
  });
}

bool ReadDeviators(
  vtkDataArray* array, std::vector<double>& u, std::vector<double>& v, std::string& why)
{
  u.resize(array->GetNumberOfTuples());
  v.resize(array->GetNumberOfTuples());
  return ForEachPlanarTensor(array, why, [&](vtkIdType k, double xx, double xy, double yy) {
    const std::complex<double> w = Deviator({ xx, xy, yy });
    u[k] = w.real();
    v[k] = w.imag();
  });
}

namespace
{
// A recycled array if only `slot` holds it (so no earlier output still shows it), else a new one.
vtkDoubleArray* Array(vtkSmartPointer<vtkDoubleArray>& slot, const char* name, int components,
  vtkIdType n)
{
  RecycledArray(slot);
  slot->SetName(name);
  slot->SetNumberOfComponents(components);
  const vtkIdType values = n * components;
  if (slot->GetSize() < values)
  {
    // Fresh memory in huge pages where the system gives them: a 1024^2 field's arrays are
    // 130 MB, whose first touch in 4 KiB pages costs far more than computing them.
    void* memory = tfd::AllocateLarge(static_cast<std::size_t>(values) * sizeof(double));
    if (memory)
    {
      slot->SetArray(static_cast<double*>(memory), values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
    }
  }
  slot->SetNumberOfTuples(n);
  return slot;
}
} // namespace

namespace
{
// Running minima and maxima of the contract arrays' components and L2 norms, the figures
// vtkDataArray::GetRange and GetFiniteRange give (ParaView asks for all of them after every
// update). Kept while the arrays are written, so nobody reads the arrays again for them.
struct ComponentRanges
{
  static constexpr int Count = 11; // xx, xy, yy, |T|^2, major x, y, |major|^2, minor ..., anisotropy
  double low[Count], high[Count];

  ComponentRanges()
  {
    std::fill(low, low + Count, std::numeric_limits<double>::max());
    std::fill(high, high + Count, std::numeric_limits<double>::lowest());
  }
  void Add(int i, double value)
  {
    low[i] = std::min(low[i], value);
    high[i] = std::max(high[i], value);
  }
  void Merge(const ComponentRanges& other)
  {
    for (int i = 0; i < Count; ++i)
    {
      low[i] = std::min(low[i], other.low[i]);
      high[i] = std::max(high[i], other.high[i]);
    }
  }
  // Component (or squared norm) i's range; roots of squared norms are taken once, here.
  void Get(int i, bool squared, double range[2]) const
  {
    range[0] = squared ? std::sqrt(low[i]) : low[i];
    range[1] = squared ? std::sqrt(high[i]) : high[i];
  }
};

// Stores an array's ranges where vtkDataArray::GetRange and GetFiniteRange look first: the
// per-component information vectors and the L2 norm keys. The values are all finite, so the
// finite ranges are the same. Set after Modified(), so the cache is newer than the values.
void CacheRanges(vtkDataArray* array, const double* components, const double norm[2])
{
  array->Modified(); // drops ranges cached for earlier values of a recycled array
  const int nc = array->GetNumberOfComponents();
  vtkInformation* info = array->GetInformation();
  for (vtkInformationInformationVectorKey* key :
    { vtkAbstractArray::PER_COMPONENT(), vtkAbstractArray::PER_FINITE_COMPONENT() })
  {
    vtkNew<vtkInformationVector> perComponent;
    perComponent->SetNumberOfInformationObjects(nc);
    for (int c = 0; c < nc; ++c)
    {
      perComponent->GetInformationObject(c)->Set(
        vtkDataArray::COMPONENT_RANGE(), components + 2 * c, 2);
    }
    info->Set(key, perComponent);
  }
  if (nc > 1)
  {
    info->Set(vtkDataArray::L2_NORM_RANGE(), norm, 2);
    info->Set(vtkDataArray::L2_NORM_FINITE_RANGE(), norm, 2);
  }
}

// Caches the ranges of the four contract arrays from what AddTensorFieldArrays gathered: the
// z row and column and the vectors' z are zero everywhere.
void CacheContractRanges(const ComponentRanges& r, vtkDataArray* tensors, vtkDataArray* major,
  vtkDataArray* minor, vtkDataArray* anisotropy)
{
  double t[18] = {}, norm[2];
  r.Get(0, false, t);     // xx
  r.Get(1, false, t + 2); // xy
  r.Get(1, false, t + 6); // yx
  r.Get(2, false, t + 8); // yy
  r.Get(3, true, norm);
  CacheRanges(tensors, t, norm);
  for (int e = 0; e < 2; ++e)
  {
    double v[6] = {};
    r.Get(4 + 3 * e, false, v);
    r.Get(5 + 3 * e, false, v + 2);
    r.Get(6 + 3 * e, true, norm);
    CacheRanges(e == 0 ? major : minor, v, norm);
  }
  double a[2];
  r.Get(10, false, a);
  CacheRanges(anisotropy, a, a);
}
} // namespace

bool AddTensorFieldArrays(vtkPointData* pd, vtkIdType n, const double* u, const double* v,
  const SymmetricTensor* base, TensorFieldArrays* recycle)
{
  TensorFieldArrays local;
  TensorFieldArrays& a = recycle ? *recycle : local;
  vtkDoubleArray* tensors = Array(a.tensors, arrays::Tensors, 9, n);
  vtkDoubleArray* major = Array(a.major, arrays::MajorEigenvector, 3, n);
  vtkDoubleArray* minor = Array(a.minor, arrays::MinorEigenvector, 3, n);
  vtkDoubleArray* anisotropy = Array(a.anisotropy, arrays::Anisotropy, 1, n);

  double* T = tensors->GetPointer(0);
  double* E1 = major->GetPointer(0);
  double* E2 = minor->GetPointer(0);
  double* A = anisotropy->GetPointer(0);
  std::atomic<bool> finite(true);
  ComponentRanges ranges;
  std::mutex merging;
  // The core's threads, not vtkSMPTools: ParaView's VTK has no threaded SMP backend.
  ParallelFor(0, n, [&](std::int64_t begin, std::int64_t end) {
    bool ok = true;
    ComponentRanges r;
    for (std::int64_t k = begin; k < end; ++k)
    {
      SymmetricTensor s = base ? base[k] : SymmetricTensor{};
      s.xx += u[k];
      s.yy -= u[k];
      s.xy += v[k];
      ok = ok && std::isfinite(s.xx) && std::isfinite(s.xy) && std::isfinite(s.yy);
      const EigenStructure e = Decompose(s);
      double* t = T + 9 * k;
      t[0] = s.xx;
      t[1] = s.xy;
      t[2] = 0.0;
      t[3] = s.xy;
      t[4] = s.yy;
      t[5] = 0.0;
      t[6] = 0.0;
      t[7] = 0.0;
      t[8] = 0.0;
      E1[3 * k] = e.major[0];
      E1[3 * k + 1] = e.major[1];
      E1[3 * k + 2] = 0.0;
      E2[3 * k] = e.minor[0];
      E2[3 * k + 1] = e.minor[1];
      E2[3 * k + 2] = 0.0;
      A[k] = e.anisotropy;
      // Squared norms summed in component order, as VTK sums them, so the roots are VTK's.
      r.Add(0, s.xx);
      r.Add(1, s.xy);
      r.Add(2, s.yy);
      r.Add(3, s.xx * s.xx + s.xy * s.xy + s.xy * s.xy + s.yy * s.yy);
      r.Add(4, e.major[0]);
      r.Add(5, e.major[1]);
      r.Add(6, e.major[0] * e.major[0] + e.major[1] * e.major[1]);
      r.Add(7, e.minor[0]);
      r.Add(8, e.minor[1]);
      r.Add(9, e.minor[0] * e.minor[0] + e.minor[1] * e.minor[1]);
      r.Add(10, e.anisotropy);
    }
    std::lock_guard<std::mutex> lock(merging);
    ranges.Merge(r);
    if (!ok)
    {
      finite = false;
    }
  });
  if (!finite)
  {
    return false;
  }
  if (n > 0)
  {
    CacheContractRanges(ranges, tensors, major, minor, anisotropy);
  }
  pd->AddArray(major);
  pd->AddArray(minor);
  pd->AddArray(anisotropy);
  pd->SetTensors(tensors);
  pd->SetVectors(major);
  return true;
}

void UseSinglePrecisionDerivedArrays(vtkPointData* pd)
{
  for (const char* name : { arrays::MajorEigenvector, arrays::MinorEigenvector, arrays::Anisotropy })
  {
    auto* doubles = vtkDoubleArray::FastDownCast(pd->GetAbstractArray(name));
    if (!doubles)
    {
      continue;
    }
    vtkNew<vtkFloatArray> floats;
    floats->SetName(name);
    floats->SetNumberOfComponents(doubles->GetNumberOfComponents());
    floats->SetNumberOfTuples(doubles->GetNumberOfTuples());
    const double* from = doubles->GetPointer(0);
    float* to = floats->GetPointer(0);
    ParallelFor(0, doubles->GetNumberOfValues(), [&](std::int64_t begin, std::int64_t end) {
      for (std::int64_t k = begin; k < end; ++k)
      {
        to[k] = static_cast<float>(from[k]);
      }
    });
    const bool active = pd->GetVectors() == doubles;
    pd->AddArray(floats); // replaces the array of the same name
    if (active)
    {
      pd->SetVectors(floats);
    }
  }
}

} // namespace tfd
