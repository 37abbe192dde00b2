// tfdDesignField and tfdDesign: the VTK plumbing around the basis field, and its bad input.
#include "tfdDesign.h"
#include "tfdDesignField.h"
#include "tfdTensorArrays.h"

#include "BasisField.h"
#include "Design.h"

#include "ClosedForm.h"
#include "ErrorObserver.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{

vtkSmartPointer<tfdDesign> TwoElementDesign()
{
  auto d = vtkSmartPointer<tfdDesign>::New();
  d->SetBounds(-2, 2, -1, 1);
  d->SetResolution(41, 21);
  d->SetDecay(0.8);
  const int w = d->AddElement("wedge", -0.5, 0.1);
  d->SetElementRotation(w, 0.3);
  const int n = d->AddElement("center", 0.7, -0.2);
  d->SetElementScale(n, 2.0);
  return d;
}

// Runs the filter, returning its output, and whatever errors it and its executive reported.
vtkDataSet* RunFilter(tfdDesignField* f, std::string* errors = nullptr)
{
  vtkNew<tfdtest::ErrorObserver> obs;
  obs->Watch(f);
  obs->Watch(f->GetExecutive());
  f->Update();
  if (errors)
  {
    *errors = obs->Errors;
  }
  return vtkDataSet::SafeDownCast(f->GetOutputDataObject(0));
}

Eigen::Matrix2d TensorAt(vtkDataSet* ds, vtkIdType k)
{
  double t[9];
  ds->GetPointData()->GetTensors()->GetTuple(k, t);
  Eigen::Matrix2d m;
  m << t[0], t[1], t[3], t[4];
  return m;
}

Eigen::Matrix2d ExpectedAt(tfdDesign* d, double x, double y)
{
  Eigen::Matrix2d t = Eigen::Matrix2d::Zero();
  for (const tfd::DesignElement& e : d->GetDesign().elements)
  {
    t += tfdtest::Contribution(e, tfd::EffectiveDecay(d->GetDesign(), e), x, y);
  }
  return t;
}

vtkSmartPointer<vtkPolyData> TriangleFan(int n)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0.1, 0.05, 0.0);
  for (int k = 0; k < n; ++k)
  {
    const double a = 2 * 3.14159265358979 * k / n;
    pts->InsertNextPoint(1.5 * std::cos(a), 0.8 * std::sin(a), 0.0);
  }
  vtkNew<vtkCellArray> tris;
  for (int k = 0; k < n; ++k)
  {
    const vtkIdType ids[3] = { 0, 1 + k, 1 + (k + 1) % n };
    tris->InsertNextCell(3, ids);
  }
  mesh->SetPoints(pts);
  mesh->SetPolys(tris);
  return mesh;
}

TEST(DesignField, GeneratesTheDomainGridWithTheContractArrays)
{
  auto design = TwoElementDesign();
  vtkNew<tfdDesignField> f;
  f->SetDesign(design);
  std::string errors;
  auto* image = vtkImageData::SafeDownCast(RunFilter(f, &errors));
  ASSERT_TRUE(image) << errors;
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 41);
  EXPECT_EQ(dims[1], 21);
  EXPECT_EQ(dims[2], 1);
  double b[6];
  image->GetBounds(b);
  EXPECT_DOUBLE_EQ(b[0], -2.0);
  EXPECT_DOUBLE_EQ(b[1], 2.0);
  EXPECT_DOUBLE_EQ(b[3], 1.0);
  vtkPointData* pd = image->GetPointData();
  ASSERT_TRUE(pd->GetTensors());
  EXPECT_STREQ(pd->GetTensors()->GetName(), tfd::arrays::Tensors);
  EXPECT_EQ(pd->GetTensors()->GetNumberOfComponents(), 9);
  ASSERT_TRUE(pd->GetArray(tfd::arrays::MajorEigenvector));
  ASSERT_TRUE(pd->GetArray(tfd::arrays::MinorEigenvector));
  ASSERT_TRUE(pd->GetArray(tfd::arrays::Anisotropy));
  EXPECT_EQ(pd->GetVectors(), pd->GetArray(tfd::arrays::MajorEigenvector));
  for (vtkIdType k = 0; k < image->GetNumberOfPoints(); k += 7)
  {
    double p[3];
    image->GetPoint(k, p);
    EXPECT_LT((TensorAt(image, k) - ExpectedAt(design, p[0], p[1])).norm(), 1e-11);
    double t[9], e1[3], e2[3];
    pd->GetTensors()->GetTuple(k, t);
    EXPECT_EQ(t[2], 0.0);
    EXPECT_EQ(t[8], 0.0);
    EXPECT_EQ(t[1], t[3]);
    pd->GetArray(tfd::arrays::MajorEigenvector)->GetTuple(k, e1);
    pd->GetArray(tfd::arrays::MinorEigenvector)->GetTuple(k, e2);
    // Major eigenvector: T e1 = lambda1 e1 with the larger eigenvalue.
    const Eigen::Matrix2d m = TensorAt(image, k);
    const Eigen::Vector2d v1(e1[0], e1[1]), v2(e2[0], e2[1]);
    EXPECT_NEAR(v1.norm(), 1.0, 1e-12);
    EXPECT_NEAR(v1.dot(v2), 0.0, 1e-12);
    EXPECT_GE(v1.dot(m * v1) + 1e-12, v2.dot(m * v2));
    EXPECT_LT((m * v1 - v1.dot(m * v1) * v1).norm(), 1e-9);
  }
}

TEST(DesignField, ReexecutesWhenTheDesignChanges)
{
  auto design = TwoElementDesign();
  vtkNew<tfdDesignField> f;
  f->SetDesign(design);
  f->Update();
  double before[9];
  f->GetOutput()->GetPointData()->GetTensors()->GetTuple(100, before);
  // A copy that still shows the first result must keep it: the filter recycles its output
  // arrays between executions only when nobody else holds them.
  vtkNew<vtkImageData> kept;
  kept->ShallowCopy(f->GetOutput());
  design->SetElementCenter(0, 1.0, 0.5);
  f->Update();
  double after[9], still[9];
  f->GetOutput()->GetPointData()->GetTensors()->GetTuple(100, after);
  kept->GetPointData()->GetTensors()->GetTuple(100, still);
  EXPECT_NE(before[0], after[0]);
  EXPECT_EQ(before[0], still[0]);
  // Without a copy held, the next execution recycles the arrays and gives the right values.
  kept->Initialize();
  design->SetElementCenter(0, -0.5, 0.1);
  f->Update();
  f->GetOutput()->GetPointData()->GetTensors()->GetTuple(100, after);
  EXPECT_EQ(before[0], after[0]);
}

TEST(DesignField, SamplesAGivenImageAndAddsItsTensors)
{
  vtkNew<vtkImageData> image;
  image->SetExtent(2, 30, -3, 12, 0, 0);
  image->SetOrigin(-1.0, 0.2, 0.0);
  image->SetSpacing(0.05, 0.07, 1.0);
  vtkNew<vtkDoubleArray> base;
  base->SetName("Input");
  base->SetNumberOfComponents(6); // XX YY ZZ XY YZ XZ
  base->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType k = 0; k < image->GetNumberOfPoints(); ++k)
  {
    base->SetTuple6(k, 1.0 + 0.001 * k, -0.5, 7.0, 0.25, 0.0, 0.0);
  }
  image->GetPointData()->SetTensors(base);
  vtkNew<vtkDoubleArray> passenger;
  passenger->SetName("Passenger");
  passenger->SetNumberOfTuples(image->GetNumberOfPoints());
  passenger->Fill(3.0);
  image->GetPointData()->AddArray(passenger);

  auto design = TwoElementDesign();
  vtkNew<tfdDesignField> f;
  f->SetDesign(design);
  f->SetInputData(image);
  std::string errors;
  auto* out = vtkImageData::SafeDownCast(RunFilter(f, &errors));
  ASSERT_TRUE(out) << errors;
  EXPECT_EQ(out->GetNumberOfPoints(), image->GetNumberOfPoints());
  EXPECT_TRUE(out->GetPointData()->GetArray("Passenger"));
  for (vtkIdType k = 0; k < out->GetNumberOfPoints(); k += 5)
  {
    double p[3];
    out->GetPoint(k, p);
    Eigen::Matrix2d expected = ExpectedAt(design, p[0], p[1]);
    expected(0, 0) += 1.0 + 0.001 * k;
    expected(1, 1) += -0.5;
    expected(0, 1) += 0.25;
    expected(1, 0) += 0.25;
    EXPECT_LT((TensorAt(out, k) - expected).norm(), 1e-11);
  }
}

TEST(DesignField, SamplesAPlanarTriangleMesh)
{
  auto mesh = TriangleFan(24);
  auto design = TwoElementDesign();
  vtkNew<tfdDesignField> f;
  f->SetDesign(design);
  f->SetInputData(mesh);
  std::string errors;
  auto* out = vtkPolyData::SafeDownCast(RunFilter(f, &errors));
  ASSERT_TRUE(out) << errors;
  EXPECT_EQ(out->GetNumberOfPolys(), 24);
  for (vtkIdType k = 0; k < out->GetNumberOfPoints(); ++k)
  {
    double p[3];
    out->GetPoint(k, p);
    EXPECT_LT((TensorAt(out, k) - ExpectedAt(design, p[0], p[1])).norm(), 1e-11);
  }
}

TEST(DesignField, ReportsProgressAndCanBeAborted)
{
  auto design = TwoElementDesign();
  design->SetResolution(400, 400);
  vtkNew<tfdDesignField> f;
  f->SetDesign(design);
  int events = 0;
  double last = -1.0;
  vtkNew<vtkCallbackCommand> progress;
  struct State
  {
    int* events;
    double* last;
    tfdDesignField* filter;
    bool abort;
  } state{ &events, &last, f.GetPointer(), false };
  progress->SetClientData(&state);
  progress->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
    auto* s = static_cast<State*>(client);
    ++*s->events;
    *s->last = *static_cast<double*>(data);
    if (s->abort && *s->last > 0.2)
    {
      s->filter->AbortExecuteOn();
    }
  });
  f->AddObserver(vtkCommand::ProgressEvent, progress);
  f->Update();
  EXPECT_GE(events, 10);
  EXPECT_DOUBLE_EQ(last, 1.0);
  EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), 160000);

  state.abort = true;
  design->SetDecay(0.9);
  f->Update();
  EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_LT(last, 1.0);
}

TEST(Design, ProgrammaticEditsAreValidated)
{
  vtkNew<tfdDesign> d;
  vtkNew<tfdtest::ErrorObserver> obs;
  obs->Watch(d);
  EXPECT_EQ(d->AddElement("vortex", 0, 0), -1);
  EXPECT_NE(obs->Errors.find("unknown element type 'vortex'"), std::string::npos);
  const int i = d->AddOrderElement(0, 0, 3, 1, 0, 0, -1);
  EXPECT_DOUBLE_EQ(d->GetElementIndex(i), -1.5);
  d->SetElementMatrix(i, 1, 2, 2, 4); // singular: refused
  EXPECT_NE(std::string(d->GetLastError()).find("full rank"), std::string::npos);
  EXPECT_DOUBLE_EQ(d->GetElementIndex(i), -1.5);
  d->SetElementScale(7, 1.0);
  EXPECT_NE(std::string(d->GetLastError()).find("no element 7"), std::string::npos);
  d->SetResolution(100000, 100000);
  EXPECT_NE(std::string(d->GetLastError()).find("exceeds the limit"), std::string::npos);
  EXPECT_FALSE(d->ReadString("{\"format\": \"tfd-design\"}"));
  EXPECT_EQ(d->GetNumberOfElements(), 1); // a failed read leaves the design as it was
  d->LoadDefault();
  EXPECT_EQ(d->GetNumberOfElements(), 5);
  EXPECT_DOUBLE_EQ(d->GetTotalIndex(), 1.0);
  EXPECT_FALSE(d->ReadFile("/nonexistent/design.json"));
}

// Bad input: each case must give an error, an empty output, and no crash.
struct BadInput
{
  const char* name;
  vtkSmartPointer<vtkDataObject> (*make)();
  const char* message;
  const char* arrayName; // selected with SetInputArrayToProcess when not null
};

vtkSmartPointer<vtkDataObject> Image3D()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(5, 5, 3);
  return image;
}
vtkSmartPointer<vtkDataObject> EmptyMesh()
{
  return vtkSmartPointer<vtkPolyData>::New();
}
vtkSmartPointer<vtkDataObject> QuadMesh()
{
  auto mesh = TriangleFan(4);
  vtkNew<vtkCellArray> quads;
  const vtkIdType ids[4] = { 1, 2, 3, 4 };
  quads->InsertNextCell(4, ids);
  mesh->SetPolys(quads);
  return mesh;
}
vtkSmartPointer<vtkDataObject> LineMesh()
{
  auto mesh = TriangleFan(4);
  vtkNew<vtkCellArray> lines;
  const vtkIdType ids[2] = { 1, 2 };
  lines->InsertNextCell(2, ids);
  mesh->SetLines(lines);
  return mesh;
}
vtkSmartPointer<vtkDataObject> CurvedMesh()
{
  auto mesh = TriangleFan(6);
  mesh->GetPoints()->SetPoint(0, 0.1, 0.05, 0.3);
  return mesh;
}
vtkSmartPointer<vtkDataObject> ZeroAreaMesh()
{
  auto mesh = TriangleFan(6);
  mesh->GetPoints()->SetPoint(2, 1.5, 0.0, 0.0); // onto point 1
  return mesh;
}
vtkSmartPointer<vtkDataObject> NaNPointMesh()
{
  auto mesh = TriangleFan(6);
  mesh->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  return mesh;
}
vtkSmartPointer<vtkDataObject> WithTensors(int components, double value, vtkIdType tuples = -1)
{
  auto mesh = TriangleFan(6);
  vtkNew<vtkDoubleArray> t;
  t->SetName("T");
  t->SetNumberOfComponents(components);
  t->SetNumberOfTuples(tuples < 0 ? mesh->GetNumberOfPoints() : tuples);
  t->Fill(0.0);
  t->SetComponent(2, 0, value);
  mesh->GetPointData()->AddArray(t);
  mesh->GetPointData()->SetTensors(t); // refused by VTK for a wrong component count
  return mesh;
}
vtkSmartPointer<vtkDataObject> NaNTensors()
{
  return WithTensors(9, std::numeric_limits<double>::quiet_NaN());
}
vtkSmartPointer<vtkDataObject> InfTensors()
{
  return WithTensors(6, std::numeric_limits<double>::infinity());
}
vtkSmartPointer<vtkDataObject> FourComponentTensors()
{
  return WithTensors(4, 1.0);
}

class DesignFieldBadInput : public ::testing::TestWithParam<BadInput>
{
};

TEST_P(DesignFieldBadInput, IsAnErrorWithEmptyOutput)
{
  vtkNew<tfdDesignField> f;
  f->SetDesign(TwoElementDesign());
  f->SetInputData(GetParam().make());
  if (GetParam().arrayName)
  {
    f->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, GetParam().arrayName);
  }
  std::string errors;
  vtkDataSet* out = RunFilter(f, &errors);
  EXPECT_NE(errors.find(GetParam().message), std::string::npos) << errors;
  EXPECT_TRUE(!out || out->GetNumberOfPoints() == 0);
}

const BadInput BadInputs[] = {
  { "Image3D", Image3D, "the input image is 3D", nullptr },
  { "EmptyMesh", EmptyMesh, "the input mesh is empty", nullptr },
  { "QuadMesh", QuadMesh, "only triangles are supported", nullptr },
  { "LineMesh", LineMesh, "only triangles are supported", nullptr },
  { "CurvedMesh", CurvedMesh, "not planar", nullptr },
  { "ZeroArea", ZeroAreaMesh, "zero area", nullptr },
  { "NaNPoint", NaNPointMesh, "NaN or infinite coordinate", nullptr },
  { "NaNTensors", NaNTensors, "NaN or infinite value (tuple 2)", nullptr },
  { "InfTensors", InfTensors, "NaN or infinite value", nullptr },
  { "FourComponents", FourComponentTensors, "has 4 components", "T" },
  { "MissingArray", FourComponentTensors, "no point array 'Missing'", "Missing" },
};

INSTANTIATE_TEST_SUITE_P(Cases, DesignFieldBadInput, ::testing::ValuesIn(BadInputs),
  [](const auto& info) { return std::string(info.param.name); });

TEST(DesignField, RefusesAbsurdSizesAndOverflow)
{
  auto design = TwoElementDesign();
  vtkNew<tfdDesignField> f;
  f->SetDesign(design);
  f->SetMaximumNumberOfPoints(500);
  std::string errors;
  vtkDataSet* out = RunFilter(f, &errors);
  EXPECT_NE(errors.find("exceeds the limit of 500 points"), std::string::npos) << errors;
  EXPECT_TRUE(!out || out->GetNumberOfPoints() == 0);

  // An order-64 element without decay over a huge domain overflows double: a clear error.
  vtkNew<tfdDesign> wild;
  wild->SetBounds(-1e6, 1e6, -1e6, 1e6);
  wild->SetResolution(8, 8);
  wild->SetDecay(0.0);
  wild->AddOrderElement(0, 0, 64, 1, 0, 0, 1);
  vtkNew<tfdDesignField> g;
  g->SetDesign(wild);
  out = RunFilter(g, &errors);
  EXPECT_NE(errors.find("overflows"), std::string::npos) << errors;
  EXPECT_TRUE(!out || out->GetNumberOfPoints() == 0);
}

} // namespace
