#include "tfdTensorArrays.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <atomic>
#include <cmath>

namespace tfd
{

bool ReadPlanarTensors(vtkDataArray* array, std::vector<SymmetricTensor>& tensors, std::string& why)
{
  const int nc = array->GetNumberOfComponents();
  if (nc != 9 && nc != 6)
  {
    why = std::string("tensor array '") + (array->GetName() ? array->GetName() : "") + "' has " +
      std::to_string(nc) + " components; expected 9 (3x3 row major) or 6 (XX, YY, ZZ, XY, YZ, XZ)";
    return false;
  }
  const vtkIdType n = array->GetNumberOfTuples();
  tensors.resize(n);
  std::atomic<vtkIdType> bad(-1);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    double t[9];
    for (vtkIdType k = begin; k < end; ++k)
    {
      array->GetTuple(k, t);
      for (int c = 0; c < nc; ++c)
      {
        if (!std::isfinite(t[c]))
        {
          bad = k;
        }
      }
      SymmetricTensor& s = tensors[k];
      if (nc == 9)
      {
        s = { t[0], 0.5 * (t[1] + t[3]), t[4] };
      }
      else
      {
        s = { t[0], t[3], t[1] };
      }
    }
  });
  if (bad >= 0)
  {
    why = std::string("tensor array '") + (array->GetName() ? array->GetName() : "") +
      "' holds a NaN or infinite value (tuple " + std::to_string(bad.load()) + ")";
    return false;
  }
  return true;
}

namespace
{
// A recycled array if only `slot` holds it (so no earlier output still shows it), else a new one.
vtkDoubleArray* Array(vtkSmartPointer<vtkDoubleArray>& slot, const char* name, int components,
  vtkIdType n)
{
  if (!slot || slot->GetReferenceCount() > 1)
  {
    slot = vtkSmartPointer<vtkDoubleArray>::New();
  }
  slot->SetName(name);
  slot->SetNumberOfComponents(components);
  slot->SetNumberOfTuples(n);
  return slot;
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
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    bool ok = true;
    for (vtkIdType k = begin; k < end; ++k)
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
    }
    if (!ok)
    {
      finite = false;
    }
  });
  if (!finite)
  {
    return false;
  }
  pd->AddArray(major);
  pd->AddArray(minor);
  pd->AddArray(anisotropy);
  pd->SetTensors(tensors);
  pd->SetVectors(major);
  return true;
}

} // namespace tfd
