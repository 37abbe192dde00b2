// The topology filters in VTK pipelines, and their agreement with VTK's own
// vtkVectorFieldTopology on the vector field alpha(T).
#include "tfdDegeneratePoints.h"
#include "tfdDesign.h"
#include "tfdDesignField.h"
#include "tfdHyperstreamlines.h"
#include "tfdSeparatrices.h"

#include "DegeneratePoints.h"
#include "Hyperstreamlines.h"
#include "RandomDesign.h"
#include "TriangleMesh.h"

#include "../Design/ErrorObserver.h"
#include "AlphaOnTriangles.h"
#include "TopologyPipeline.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVectorFieldTopology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

namespace
{

vtkSmartPointer<tfdDesign> Wrap(const tfd::Design& d, int n)
{
  auto design = vtkSmartPointer<tfdDesign>::New();
  tfd::Design copy = d;
  copy.domain.bounds = { -1.0, 1.0, -1.0, 1.0 };
  copy.domain.resolution = { n, n };
  design->SetDesign(copy);
  return design;
}

vtkSmartPointer<vtkImageData> Field(tfdDesign* design)
{
  vtkNew<tfdDesignField> f;
  f->SetDesign(design);
  f->Update();
  return vtkImageData::SafeDownCast(f->GetOutput());
}

double IndexSum(vtkPolyData* points)
{
  double s = 0.0;
  vtkDataArray* index = points->GetPointData()->GetArray("TensorIndex");
  for (vtkIdType k = 0; k < points->GetNumberOfPoints(); ++k)
  {
    s += index->GetTuple1(k);
  }
  return s;
}

TEST(DegeneratePointsFilter, FindsTheDefaultDesignsPoints)
{
  vtkNew<tfdDesign> design;
  design->LoadDefault();
  vtkNew<tfdDesignField> field;
  field->SetDesign(design);
  vtkNew<tfdDegeneratePoints> points;
  points->SetInputConnection(field->GetOutputPort());
  points->Update();
  vtkPolyData* out = points->GetOutput();
  // The two centers and two trisectors asked for, and a trisector-wedge pair that the sum of the
  // basis fields makes between the lower trisector and the centers (as in paper 1's Fig. 10,
  // whose initial field also has extra wedges).
  ASSERT_EQ(out->GetNumberOfPoints(), 6);
  EXPECT_EQ(out->GetNumberOfVerts(), 6);
  auto* names = vtkStringArray::SafeDownCast(out->GetPointData()->GetAbstractArray("TypeName"));
  ASSERT_TRUE(names);
  int centers = 0, trisectors = 0, wedges = 0;
  for (vtkIdType k = 0; k < 6; ++k)
  {
    centers += names->GetValue(k) == "center";
    trisectors += names->GetValue(k) == "trisector";
    wedges += names->GetValue(k) == "wedge";
  }
  EXPECT_EQ(centers, 2);
  EXPECT_EQ(trisectors, 3);
  EXPECT_EQ(wedges, 1);
  EXPECT_DOUBLE_EQ(IndexSum(out), 1.0);
  // CellId is the image cell the point lies in.
  auto* image = vtkImageData::SafeDownCast(field->GetOutput());
  vtkDataArray* cell = out->GetPointData()->GetArray("CellId");
  for (vtkIdType k = 0; k < 6; ++k)
  {
    double x[3], pcoords[3], weights[8];
    out->GetPoint(k, x);
    int subId;
    EXPECT_EQ(image->FindCell(x, nullptr, -1, 1e-9, subId, pcoords, weights),
      static_cast<vtkIdType>(cell->GetTuple1(k)));
  }
}

// The ElementId of every point: which design element's centre it is.
std::vector<int> ElementIds(tfdDesign* design, bool withElements = true)
{
  vtkNew<tfdDesignField> field;
  field->SetDesign(design);
  field->Update();
  vtkSmartPointer<vtkDataSet> input = field->GetOutput();
  if (!withElements)
  {
    input = vtkSmartPointer<vtkImageData>::New();
    input->ShallowCopy(field->GetOutput());
    input->GetFieldData()->Initialize();
  }
  vtkNew<tfdDegeneratePoints> points;
  points->SetInputData(input);
  points->Update();
  vtkDataArray* ids = points->GetOutput()->GetPointData()->GetArray("ElementId");
  std::vector<int> out;
  for (vtkIdType k = 0; ids && k < ids->GetNumberOfTuples(); ++k)
  {
    out.push_back(static_cast<int>(ids->GetTuple1(k)));
  }
  EXPECT_EQ(static_cast<vtkIdType>(out.size()), points->GetOutput()->GetNumberOfPoints());
  return out;
}

TEST(DegeneratePointsFilter, PointsKnowTheirElements)
{
  // The default design's four singular elements: summed, three of their points stay within a
  // merge radius of their centres and one drifts away; combined exact, all four are there.
  vtkNew<tfdDesign> design;
  design->LoadDefault();
  std::vector<int> singular;
  for (int k = 0; k < design->GetNumberOfElements(); ++k)
  {
    if (design->GetElementIndex(k) != 0.0)
    {
      singular.push_back(k);
    }
  }
  ASSERT_EQ(singular.size(), 4u);
  auto designed = [](std::vector<int> ids) {
    ids.erase(std::remove(ids.begin(), ids.end(), -1), ids.end());
    std::sort(ids.begin(), ids.end());
    return ids;
  };
  const std::vector<int> summed = designed(ElementIds(design));
  EXPECT_EQ(summed.size(), 3u);
  EXPECT_TRUE(std::includes(singular.begin(), singular.end(), summed.begin(), summed.end()));
  design->SetCombine("exact");
  EXPECT_EQ(designed(ElementIds(design)), singular);
  // A field that names no elements: every point is -1.
  const std::vector<int> unnamed = ElementIds(design, false);
  EXPECT_FALSE(unnamed.empty());
  EXPECT_EQ(designed(unnamed), std::vector<int>{});
}

TEST(DegeneratePointsFilter, AgreesWithVectorFieldTopologyOnAlpha)
{
  std::mt19937 rng(41);
  const int n = 41;
  const double h = 2.0 / (n - 1);
  int compared = 0;
  int trial = 0;
  while (trial < 100)
  {
    const tfd::Design random = tfdtest::RandomDesign(rng, 1 + trial % 6);
    // With regular elements alone, all of alpha(T) is parallel: vtkVectorFieldTopology's rounded
    // solve then reports spurious zeros (AlphaOfAUniformFieldHasNoZeros); tfd's exact signs
    // report none. Compare where both are well posed.
    bool singular = false;
    for (const auto& e : random.elements)
    {
      singular = singular || tfd::IsSingular(e.type);
    }
    if (!singular)
    {
      continue;
    }
    ++trial;
    auto design = Wrap(random, n);
    auto image = Field(design);
    vtkNew<tfdDegeneratePoints> ours;
    ours->SetInputData(image);
    ours->MergeClustersOff();
    ours->Update();
    vtkPolyData* mine = ours->GetOutput();

    vtkNew<vtkVectorFieldTopology> peer;
    peer->SetInputData(tfdtest::AlphaOnTriangles(image));
    peer->SetMaxNumSteps(0);
    peer->Update();
    vtkPolyData* theirs = vtkPolyData::SafeDownCast(peer->GetOutputDataObject(0));
    ASSERT_TRUE(theirs);
    ASSERT_EQ(theirs->GetNumberOfPoints(), mine->GetNumberOfPoints()) << "trial " << trial;
    vtkDataArray* type = theirs->GetPointData()->GetArray("type");
    vtkDataArray* index = mine->GetPointData()->GetArray("TensorIndex");
    ASSERT_TRUE(type);
    for (vtkIdType k = 0; k < theirs->GetNumberOfPoints(); ++k)
    {
      double x[3];
      theirs->GetPoint(k, x);
      vtkIdType best = -1;
      double distance = std::numeric_limits<double>::max();
      for (vtkIdType m = 0; m < mine->GetNumberOfPoints(); ++m)
      {
        double y[3];
        mine->GetPoint(m, y);
        const double dd = std::hypot(x[0] - y[0], x[1] - y[1]);
        if (dd < distance)
        {
          distance = dd;
          best = m;
        }
      }
      EXPECT_LT(distance, 1e-3 * h) << "trial " << trial;
      // Vector index twice the tensor index: a saddle of alpha(T) is a trisector.
      const bool saddle = static_cast<int>(type->GetTuple1(k)) == 1; // SADDLE_2D
      EXPECT_DOUBLE_EQ(index->GetTuple1(best), saddle ? -0.5 : 0.5) << "trial " << trial;
      ++compared;
    }
  }
  EXPECT_GT(compared, 200);
}

TEST(DegeneratePointsFilter, AlphaOfAUniformFieldHasNoZeros)
{
  tfd::Design d;
  tfd::DesignElement e;
  e.type = tfd::ElementType::Regular;
  e.direction = { 0.3, 1.0 };
  d.elements.push_back(e);
  auto image = Field(Wrap(d, 41));
  vtkNew<tfdDegeneratePoints> ours;
  ours->SetInputData(image);
  ours->Update();
  EXPECT_EQ(ours->GetOutput()->GetNumberOfPoints(), 0);
  vtkNew<vtkVectorFieldTopology> peer;
  peer->SetInputData(tfdtest::AlphaOnTriangles(image));
  peer->SetMaxNumSteps(0);
  peer->Update();
  // Recorded, not required: the peer's count here is what docs/topology.md explains.
  RecordProperty("VectorFieldTopologyPoints",
    static_cast<int>(vtkPolyData::SafeDownCast(peer->GetOutputDataObject(0))->GetNumberOfPoints()));
}

TEST(DegeneratePointsFilter, PoincareHopfOnAMeshWithAHole)
{
  // The annulus of Testing/Data/Meshes/disk.vtp, built here: points in rings, fan triangles.
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> tris;
  const int rings = 12, around = 60;
  for (int r = 0; r < rings; ++r)
  {
    for (int k = 0; k < around; ++k)
    {
      const double radius = 0.2 + 0.8 * r / (rings - 1), a = 2 * 3.14159265358979 * k / around;
      pts->InsertNextPoint(radius * std::cos(a), radius * std::sin(a), 0.0);
    }
  }
  for (int r = 0; r + 1 < rings; ++r)
  {
    for (int k = 0; k < around; ++k)
    {
      const vtkIdType a = r * around + k, b = r * around + (k + 1) % around;
      const vtkIdType c = a + around, d = b + around;
      const vtkIdType t1[3] = { a, b, d }, t2[3] = { a, d, c };
      tris->InsertNextCell(3, t1);
      tris->InsertNextCell(3, t2);
    }
  }
  mesh->SetPoints(pts);
  mesh->SetPolys(tris);
  std::mt19937 rng(43);
  for (int trial = 0; trial < 10; ++trial)
  {
    auto design = Wrap(tfdtest::RandomDesign(rng, 4), 3);
    const auto points = tfdtest::UnmergedPointsOnMesh(design, mesh);
    // Boundary winding of alpha(T), outer ring counterclockwise and inner ring clockwise.
    vtkDataSet* f = vtkDataSet::SafeDownCast(points->GetInputDataObject(0, 0));
    std::vector<double> xy, u, v;
    std::vector<tfd::TriangleMesh::Id> ids;
    for (vtkIdType p = 0; p < f->GetNumberOfPoints(); ++p)
    {
      double x[3], t[9];
      f->GetPoint(p, x);
      f->GetPointData()->GetTensors()->GetTuple(p, t);
      xy.insert(xy.end(), { x[0], x[1] });
      u.push_back(0.5 * (t[0] - t[4]));
      v.push_back(t[1]);
    }
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      for (int k = 0; k < 3; ++k)
      {
        ids.push_back(mesh->GetCell(c)->GetPointId(k));
      }
    }
    const auto tm = tfd::TriangleMesh::FromTriangles(xy, ids);
    EXPECT_NEAR(IndexSum(points->GetOutput()),
      0.5 * tfd::DomainBoundaryWinding(tm, u.data(), v.data()), 1e-9);
  }
}

// The same mesh stored every way tfd reads meshes: double or float points, 64- or 32-bit
// connectivity, counterclockwise or partly clockwise triangles. The points found must not change.
TEST(DegeneratePointsFilter, MeshStorageDoesNotChangeTheResult)
{
  std::mt19937 rng(47);
  auto design = Wrap(tfdtest::RandomDesign(rng, 5), 3);
  const int n = 40;
  auto build = [&](bool doublePoints, bool storage32, bool flipSome) {
    vtkNew<vtkPolyData> mesh;
    vtkNew<vtkPoints> pts;
    pts->SetDataType(doublePoints ? VTK_DOUBLE : VTK_FLOAT);
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        pts->InsertNextPoint(-1.0 + 2.0 * i / (n - 1), -1.0 + 2.0 * j / (n - 1), 0.0);
      }
    }
    vtkNew<vtkCellArray> tris;
    if (storage32)
    {
      tris->Use32BitStorage();
    }
    for (int j = 0; j + 1 < n; ++j)
    {
      for (int i = 0; i + 1 < n; ++i)
      {
        const vtkIdType a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
        const bool flip = flipSome && (i + j) % 3 == 0;
        const vtkIdType t1[3] = { a, flip ? c : b, flip ? b : c };
        const vtkIdType t2[3] = { a, c, d };
        tris->InsertNextCell(3, t1);
        tris->InsertNextCell(3, t2);
      }
    }
    mesh->SetPoints(pts);
    mesh->SetPolys(tris);
    const auto points = tfdtest::UnmergedPointsOnMesh(design, mesh);
    std::vector<std::array<double, 3>> found;
    vtkPolyData* out = points->GetOutput();
    for (vtkIdType k = 0; k < out->GetNumberOfPoints(); ++k)
    {
      double x[3];
      out->GetPoint(k, x);
      found.push_back({ x[0], x[1], out->GetPointData()->GetArray("TensorIndex")->GetTuple1(k) });
    }
    std::sort(found.begin(), found.end());
    return found;
  };
  const auto reference = build(true, false, false);
  ASSERT_FALSE(reference.empty());
  for (int variant = 1; variant < 8; ++variant)
  {
    const auto other = build(variant & 1, variant & 2, variant & 4);
    ASSERT_EQ(other.size(), reference.size()) << "variant " << variant;
    for (std::size_t k = 0; k < other.size(); ++k)
    {
      EXPECT_NEAR(other[k][0], reference[k][0], 1e-6) << "variant " << variant;
      EXPECT_NEAR(other[k][1], reference[k][1], 1e-6) << "variant " << variant;
      EXPECT_EQ(other[k][2], reference[k][2]) << "variant " << variant;
    }
  }
}

// The separatrices of one element at (0.05, -0.03) on an 81 x 81 grid.
vtkSmartPointer<tfdSeparatrices> SeparatricesOfOne(const char* type)
{
  vtkNew<tfdDesign> design;
  design->AddElement(type, 0.05, -0.03);
  design->SetResolution(81, 81);
  return tfdtest::SeparatricesOfDesign(design);
}

TEST(SeparatricesFilter, TracesThreeMajorAndThreeMinorFromATrisector)
{
  const auto separatrices = SeparatricesOfOne("trisector");
  vtkPolyData* out = separatrices->GetOutput();
  ASSERT_EQ(out->GetNumberOfLines(), 6);
  vtkDataArray* family = out->GetCellData()->GetArray("Family");
  vtkDataArray* seed = out->GetCellData()->GetArray("SeedPointId");
  vtkDataArray* end = out->GetCellData()->GetArray("Termination");
  ASSERT_TRUE(family && seed && end && out->GetCellData()->GetAbstractArray("TerminationName"));
  int major = 0;
  for (vtkIdType c = 0; c < 6; ++c)
  {
    major += family->GetTuple1(c) == 0;
    EXPECT_EQ(seed->GetTuple1(c), 0);
    EXPECT_EQ(end->GetTuple1(c), static_cast<int>(tfd::Termination::Boundary));
  }
  EXPECT_EQ(major, 3);
  // Without the points connected, the filter finds them itself: the same lines.
  vtkNew<tfdSeparatrices> alone;
  alone->SetInputConnection(separatrices->GetInputConnection(0, 0));
  alone->TraceMinorOff();
  alone->Update();
  EXPECT_EQ(alone->GetOutput()->GetNumberOfLines(), 3);
}

// A saddle is a merged point (a cluster of first-order points): four rays of each family, found
// on a circle around it, with the points connected (typed by tfdDegeneratePoints) or found here.
TEST(SeparatricesFilter, TracesFourMajorAndFourMinorFromASaddle)
{
  const auto separatrices = SeparatricesOfOne("saddle");
  vtkPolyData* out = separatrices->GetOutput();
  ASSERT_EQ(out->GetNumberOfLines(), 8);
  vtkDataArray* family = out->GetCellData()->GetArray("Family");
  int major = 0;
  for (vtkIdType c = 0; c < 8; ++c)
  {
    major += family->GetTuple1(c) == 0;
  }
  EXPECT_EQ(major, 4);
  vtkNew<tfdSeparatrices> alone;
  alone->SetInputConnection(separatrices->GetInputConnection(0, 0));
  alone->Update();
  EXPECT_EQ(alone->GetOutput()->GetNumberOfLines(), 8);
}

// Without input 1 the separatrices' seeds are the wedges and trisectors tfdDegeneratePoints
// finds with the same MergeClusters and MergeRadius. A wedge beside a saddle gives, on a coarse
// grid, a wedge and two trisectors about 15 edge lengths from it; a radius of 20 edge lengths
// merges them into one point of index -1/2 (a trisector), and the separatrices leave it alone.
TEST(SeparatricesFilter, MergeRadiusChangesTheSeedsAsItChangesThePoints)
{
  vtkNew<tfdDesign> design;
  design->SetBounds(-1.0, 1.0, -1.0, 1.0);
  design->SetResolution(41, 41);
  design->SetDecay(4.0);
  design->AddElement("wedge", -0.1, 0.013);
  design->AddElement("saddle", 0.1, -0.011);
  vtkNew<tfdDesignField> field;
  field->SetDesign(design);
  using Seeds = std::vector<std::array<double, 2>>;
  auto pointSeeds = [&](double radius) {
    vtkNew<tfdDegeneratePoints> points;
    points->SetInputConnection(field->GetOutputPort());
    points->SetMergeRadius(radius);
    points->Update();
    vtkPolyData* out = points->GetOutput();
    Seeds seeds;
    for (vtkIdType k = 0; k < out->GetNumberOfPoints(); ++k)
    {
      const int type = static_cast<int>(out->GetPointData()->GetArray("Type")->GetTuple1(k));
      if (type == static_cast<int>(tfd::DegenerateType::Wedge) ||
        type == static_cast<int>(tfd::DegenerateType::Trisector))
      {
        double x[3];
        out->GetPoint(k, x);
        seeds.push_back({ x[0], x[1] });
      }
    }
    return seeds;
  };
  auto separatrixSeeds = [&](double radius) {
    vtkNew<tfdSeparatrices> separatrices;
    separatrices->SetInputConnection(field->GetOutputPort());
    separatrices->SetMergeRadius(radius);
    separatrices->Update();
    vtkPolyData* out = separatrices->GetOutput();
    Seeds seeds;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      double x[3];
      out->GetPoint(out->GetCell(c)->GetPointId(0), x); // a separatrix starts at its seed
      seeds.push_back({ x[0], x[1] });
    }
    std::sort(seeds.begin(), seeds.end());
    seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
    return seeds;
  };
  const double radii[2] = { 3.0, 20.0 };
  Seeds found[2];
  for (int r = 0; r < 2; ++r)
  {
    Seeds expected = pointSeeds(radii[r]);
    std::sort(expected.begin(), expected.end());
    found[r] = separatrixSeeds(radii[r]);
    EXPECT_EQ(found[r], expected) << "merge radius " << radii[r];
  }
  EXPECT_EQ(found[0].size(), 3u); // the wedge and the two trisectors
  EXPECT_EQ(found[1].size(), 1u); // the merged trisector
}

TEST(HyperstreamlinesFilter, FromSeedsAndEvenlySpaced)
{
  vtkNew<tfdDesign> design;
  design->AddElement("center", 0.0, 0.0);
  design->SetResolution(101, 101);
  vtkNew<tfdDesignField> field;
  field->SetDesign(design);
  vtkNew<vtkPolyData> seeds;
  vtkNew<vtkPoints> sp;
  sp->InsertNextPoint(0.3, 0.0, 0.0);
  sp->InsertNextPoint(0.0, 0.6, 0.0);
  seeds->SetPoints(sp);
  vtkNew<tfdHyperstreamlines> lines;
  lines->SetInputConnection(field->GetOutputPort());
  lines->SetInputData(1, seeds);
  lines->Update();
  vtkPolyData* out = lines->GetOutput();
  ASSERT_EQ(out->GetNumberOfLines(), 2);
  vtkDataArray* end = out->GetCellData()->GetArray("Termination");
  EXPECT_EQ(end->GetTuple1(0), static_cast<int>(tfd::Termination::Closed));
  EXPECT_EQ(end->GetTuple1(1), static_cast<int>(tfd::Termination::Closed));
  EXPECT_TRUE(out->GetCellData()->GetArray("TerminationBackward"));

  vtkNew<tfdHyperstreamlines> even;
  even->SetInputConnection(field->GetOutputPort());
  even->SetSeedingToEvenlySpaced();
  even->SetSeparation(0.1);
  even->Update();
  EXPECT_GT(even->GetOutput()->GetNumberOfLines(), 5);
  EXPECT_EQ(even->GetOutput()->GetCellData()->GetArray("SeedPointId")->GetTuple1(0), -1);
}

// Bad input for every topology filter: an error, no crash.
template <typename Filter>
std::string ErrorsFor(vtkDataObject* input)
{
  vtkNew<Filter> f;
  vtkNew<tfdtest::ErrorObserver> obs;
  obs->Watch(f);
  obs->Watch(f->GetExecutive());
  f->SetInputData(input);
  f->Update();
  return obs->Errors;
}

TEST(TopologyFilters, RejectBadInput)
{
  vtkNew<tfdDesign> design;
  design->AddElement("wedge", 0.0, 0.0);
  design->SetResolution(11, 11);
  auto good = Field(design);

  vtkNew<vtkImageData> noTensors;
  noTensors->SetDimensions(5, 5, 1);
  vtkNew<vtkImageData> image3D;
  image3D->DeepCopy(good);
  image3D->SetDimensions(11, 11, 1);
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(3, 3, 3);
  vtkNew<vtkDoubleArray> t;
  t->SetNumberOfComponents(9);
  t->SetNumberOfTuples(27);
  t->Fill(0.0);
  volume->GetPointData()->SetTensors(t);
  vtkNew<vtkImageData> nan;
  nan->DeepCopy(good);
  nan->GetPointData()->GetTensors()->SetComponent(7, 0, std::numeric_limits<double>::quiet_NaN());
  vtkNew<vtkPolyData> quads;
  {
    vtkNew<vtkPoints> p;
    p->InsertNextPoint(0, 0, 0);
    p->InsertNextPoint(1, 0, 0);
    p->InsertNextPoint(1, 1, 0);
    p->InsertNextPoint(0, 1, 0);
    vtkNew<vtkCellArray> c;
    const vtkIdType q[4] = { 0, 1, 2, 3 };
    c->InsertNextCell(4, q);
    quads->SetPoints(p);
    quads->SetPolys(c);
    vtkNew<vtkDoubleArray> qt;
    qt->SetNumberOfComponents(9);
    qt->SetNumberOfTuples(4);
    qt->Fill(1.0);
    quads->GetPointData()->SetTensors(qt);
  }
  const std::pair<vtkDataObject*, const char*> cases[] = { { noTensors, "no point tensors" },
    { volume, "is 3D" }, { nan, "NaN or infinite value (tuple 7)" },
    { quads, "only triangles are supported" } };
  for (const auto& c : cases)
  {
    EXPECT_NE(ErrorsFor<tfdDegeneratePoints>(c.first).find(c.second), std::string::npos) << c.second;
    EXPECT_NE(ErrorsFor<tfdSeparatrices>(c.first).find(c.second), std::string::npos) << c.second;
  }
  EXPECT_NE(ErrorsFor<tfdHyperstreamlines>(good).find("no seed points"), std::string::npos);
}

} // namespace
