// Pieces, as a distributed run (ParaView's pvbatch under MPI) asks for them, without MPI: each
// piece of tfdDesignField's grid is the whole grid's values bit for bit, with its ghost
// rows, and tfdDegeneratePoints over the pieces reports every point of the whole field exactly
// once (the owner rule of docs/paraview.md), also for points exactly on piece boundaries; the
// reader of design files is tfdDesignField with a file name. The field and its points are the
// same bit for bit whatever the number of threads.
#include "tfdDegeneratePoints.h"
#include "tfdDesign.h"
#include "tfdDesignField.h"
#include "tfdDesignReader.h"
#include "tfdSeparatrices.h"

#include "ErrorObserver.h"
#include "Parallel.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace
{

// Rows where 2, 3 and 4 slabs of an ny-row grid meet, as vtkExtentTranslator splits them.
std::vector<int> SlabBoundaries(int ny)
{
  std::vector<int> rows;
  for (int n = 2; n <= 4; ++n)
  {
    for (int p = 1; p < n; ++p)
    {
      rows.push_back(p * (ny - 1) / n);
    }
  }
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  return rows;
}

// Singular elements, some exactly on the grid rows where pieces meet.
vtkNew<tfdDesign> BoundaryDesign(int nx, int ny)
{
  vtkNew<tfdDesign> d;
  d->SetBounds(-3, 3, -2, 2);
  d->SetResolution(nx, ny);
  d->SetDecay(0.7);
  const double spacing = 4.0 / (ny - 1);
  const char* kinds[] = { "wedge", "trisector", "center", "node", "saddle" };
  int k = 0;
  for (int row : SlabBoundaries(ny))
  {
    d->AddElement(kinds[k % 5], -2.4 + 1.1 * k, -2.0 + row * spacing);
    ++k;
  }
  d->AddElement("wedge", 0.3, 0.77);
  d->AddRegularElement(0.0, 0.0, 1.0, 0.3, 1.0);
  return d;
}

using Point = std::array<double, 4>; // index, type, x, y

// One piece of the degenerate points of the design's field, as a distributed run asks for it;
// the field's filter stays alive with the points.
struct Piece
{
  vtkNew<tfdDesignField> field;
  vtkNew<tfdDegeneratePoints> points;
  Piece(tfdDesign* design, int piece, int pieces)
  {
    this->field->SetDesign(design);
    this->points->SetInputConnection(this->field->GetOutputPort());
    this->points->UpdatePiece(piece, pieces, 0);
  }
};

std::vector<Point> PointsOf(vtkPolyData* p)
{
  std::vector<Point> out;
  for (vtkIdType k = 0; k < p->GetNumberOfPoints(); ++k)
  {
    double x[3];
    p->GetPoint(k, x);
    out.push_back({ p->GetPointData()->GetArray("TensorIndex")->GetTuple1(k),
      p->GetPointData()->GetArray("Type")->GetTuple1(k), x[0], x[1] });
  }
  return out;
}

} // namespace

TEST(DesignPieces, EachPieceIsItsSlabOfTheWholeGridsValuesWithGhostRows)
{
  auto design = BoundaryDesign(61, 47);
  vtkNew<tfdDesignField> whole;
  whole->SetDesign(design);
  whole->Update();
  auto* all = vtkImageData::SafeDownCast(whole->GetOutputDataObject(0));
  vtkDataArray* reference = all->GetPointData()->GetTensors();
  const int pieces = 3;
  int covered = 0;
  for (int piece = 0; piece < pieces; ++piece)
  {
    // The request of a piece of the degenerate points: the field's piece and its ghost levels.
    Piece asked(design, piece, pieces);
    const int ghosts = 5; // ceil(MergeRadius = 3) + 2 rings
    auto* image = vtkImageData::SafeDownCast(asked.field->GetOutputDataObject(0));
    int e[6];
    image->GetExtent(e);
    // Slabs of whole rows, grown by the ghost levels inside the grid.
    EXPECT_EQ(e[0], 0);
    EXPECT_EQ(e[1], 60);
    EXPECT_EQ(e[2], piece == 0 ? 0 : piece * 46 / pieces - ghosts);
    EXPECT_EQ(e[3], piece == pieces - 1 ? 46 : (piece + 1) * 46 / pieces + ghosts);
    vtkDataArray* tensors = image->GetPointData()->GetTensors();
    ASSERT_EQ(tensors->GetNumberOfTuples(), image->GetNumberOfPoints());
    for (int j = e[2]; j <= e[3]; ++j)
    {
      for (int i = e[0]; i <= e[1]; ++i)
      {
        const vtkIdType local = (j - e[2]) * 61 + (i - e[0]);
        for (int c = 0; c < 9; ++c)
        {
          ASSERT_EQ(tensors->GetComponent(local, c), reference->GetComponent(j * 61 + i, c))
            << "piece " << piece << " point " << i << ", " << j;
        }
      }
    }
    covered += e[3] - e[2] + 1 - (piece == 0 ? 0 : ghosts) - (piece == pieces - 1 ? 0 : ghosts);
  }
  EXPECT_EQ(covered, 47 + pieces - 1); // the slabs cover every row, sharing their boundary rows
}

TEST(DesignPieces, DegeneratePointsOverPiecesAreTheWholeFieldsOnce)
{
  auto design = BoundaryDesign(241, 181);
  vtkNew<tfdDesignField> whole;
  whole->SetDesign(design);
  vtkNew<tfdDegeneratePoints> serial;
  serial->SetInputConnection(whole->GetOutputPort());
  serial->Update();
  std::vector<Point> expected = PointsOf(serial->GetOutput());
  ASSERT_GE(expected.size(), 6u); // one per singular element, five of them on slab boundaries
  std::sort(expected.begin(), expected.end());
  for (int pieces = 1; pieces <= 4; ++pieces)
  {
    std::vector<Point> got;
    for (int piece = 0; piece < pieces; ++piece)
    {
      Piece asked(design, piece, pieces);
      const std::vector<Point> mine = PointsOf(asked.points->GetOutput());
      got.insert(got.end(), mine.begin(), mine.end());
    }
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got.size(), expected.size()) << pieces << " pieces";
    for (std::size_t k = 0; k < got.size(); ++k)
    {
      EXPECT_EQ(got[k][0], expected[k][0]) << pieces << " pieces, point " << k;
      EXPECT_EQ(got[k][1], expected[k][1]) << pieces << " pieces, point " << k;
      EXPECT_NEAR(got[k][2], expected[k][2], 1e-9) << pieces << " pieces, point " << k;
      EXPECT_NEAR(got[k][3], expected[k][3], 1e-9) << pieces << " pieces, point " << k;
    }
  }
}

namespace
{
// The field's arrays and the degenerate points' positions and indices of one run, as raw values.
std::vector<double> FieldAndPoints(tfdDesign* design)
{
  vtkNew<tfdDesignField> field;
  field->SetDesign(design);
  vtkNew<tfdDegeneratePoints> points;
  points->SetInputConnection(field->GetOutputPort());
  points->Update();
  std::vector<double> values;
  vtkPointData* pd = vtkImageData::SafeDownCast(field->GetOutputDataObject(0))->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    for (vtkIdType k = 0; k < array->GetNumberOfValues(); ++k)
    {
      values.push_back(array->GetComponent(k / array->GetNumberOfComponents(),
        static_cast<int>(k % array->GetNumberOfComponents())));
    }
    double range[2];
    array->GetRange(range, -1);
    values.insert(values.end(), range, range + 2);
  }
  for (const Point& p : PointsOf(points->GetOutput()))
  {
    values.insert(values.end(), p.begin(), p.end());
  }
  return values;
}
} // namespace

// The filters' loops run on the core's threads (Parallel.h); a loop started inside a running
// loop's body runs on its caller's thread, which gives the one-thread run to compare with.
TEST(DesignPieces, FieldAndPointsAreTheSameOnOneThreadAsOnAll)
{
  if (tfd::ParallelConcurrency() < 2)
  {
    GTEST_SKIP() << "one thread only (TFD_NUM_THREADS or the machine)";
  }
  auto design = BoundaryDesign(401, 301); // 240,000 triangles: four blocks of the zeros' search
  const std::vector<double> all = FieldAndPoints(design);
  ASSERT_GT(all.size(), 401u * 301u * 16u);
  std::vector<double> alone[2];
  tfd::ParallelForEach(0, 2, [&](std::int64_t k) { alone[k] = FieldAndPoints(design); });
  for (const std::vector<double>& one : alone)
  {
    ASSERT_EQ(one.size(), all.size());
    EXPECT_EQ(std::memcmp(one.data(), all.data(), all.size() * sizeof(double)), 0);
  }
}

TEST(DesignPieces, SeparatricesOverPiecesAreTheSerialOnes)
{
  auto design = BoundaryDesign(121, 91);
  vtkNew<tfdDesignField> f;
  f->SetDesign(design);
  vtkNew<tfdSeparatrices> serial;
  serial->SetInputConnection(f->GetOutputPort());
  serial->Update();
  const vtkIdType lines = serial->GetOutput()->GetNumberOfLines();
  const vtkIdType points = serial->GetOutput()->GetNumberOfPoints();
  ASSERT_GT(lines, 10);
  vtkIdType gotLines = 0, gotPoints = 0;
  for (int piece = 0; piece < 3; ++piece)
  {
    vtkNew<tfdSeparatrices> s;
    s->SetInputConnection(f->GetOutputPort());
    s->UpdatePiece(piece, 3, 0);
    gotLines += s->GetOutput()->GetNumberOfLines();
    gotPoints += s->GetOutput()->GetNumberOfPoints();
    EXPECT_GT(s->GetOutput()->GetNumberOfLines(), 0) << "piece " << piece << " traced none";
  }
  EXPECT_EQ(gotLines, lines);
  EXPECT_EQ(gotPoints, points);
}

TEST(DesignReader, ReadsTheFileAndOverridesTheResolution)
{
  vtkNew<tfdDesignReader> reader;
  reader->SetFileName(TFD_DATA_DIR "/Designs/default.json");
  reader->SetResolution(80, 60);
  reader->Update();
  auto* image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 80);
  EXPECT_EQ(dims[1], 60);
  EXPECT_EQ(tfdDesignReader::CanReadFile(TFD_DATA_DIR "/Designs/default.json"), 1);
  EXPECT_EQ(tfdDesignReader::CanReadFile(TFD_DATA_DIR "/Images/shapes.json"), 0);
  // A second update runs nothing again.
  const vtkMTimeType before = image->GetMTime();
  reader->Update();
  EXPECT_EQ(image->GetMTime(), before);
}

TEST(DesignReader, BadFilesAreErrorsWithEmptyOutput)
{
  const std::string broken = testing::TempDir() + "tfd-broken-design.json";
  std::ofstream(broken) << "{\"format\": \"tfd-design\", \"version\": 1, \"elements\": [{\"type\": 3}]}";
  for (const std::string& name : { broken, std::string("/nonexistent/design.json") })
  {
    vtkNew<tfdDesignReader> reader;
    reader->SetFileName(name.c_str());
    vtkNew<tfdtest::ErrorObserver> obs;
    obs->Watch(reader);
    obs->Watch(reader->GetExecutive());
    reader->Update();
    EXPECT_NE(obs->Errors.find(name), std::string::npos) << obs->Errors;
    EXPECT_EQ(vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0))->GetNumberOfPoints(), 0);
  }
  std::remove(broken.c_str());
}
