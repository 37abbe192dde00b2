// Strokes files: what reads, and the error (with its JSON path) each malformed document gets.
#include "Error.h"
#include "LineSingularity.h"
#include "StrokesFile.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace
{

std::string ErrorOf(const std::string& json)
{
  try
  {
    tfd::ParseStrokes(json);
  }
  catch (const tfd::Error& e)
  {
    return e.what();
  }
  return "";
}

TEST(StrokesFile, ReadsStrokesAndSplineChanges)
{
  const tfd::StrokesDocument d = tfd::ParseStrokes(R"({
    "strokes": [{"points": [[1, 2], [3.5, 4]]}, {"points": [[10, 20]]}],
    "splines": [{"region": 2, "spline": 3, "inward": "discontinuous"},
                {"region": 1, "spline": 0, "inward": "continuous", "outward": "continuous"}]})");
  ASSERT_EQ(d.strokes.size(), 2u);
  ASSERT_EQ(d.strokes[0].points.size(), 2u);
  EXPECT_EQ(d.strokes[0].points[1][0], 3.5);
  EXPECT_EQ(d.strokes[0].points[1][1], 4.0);
  EXPECT_EQ(d.strokes[1].points[0][1], 20.0);
  ASSERT_EQ(d.splines.size(), 2u);
  EXPECT_EQ(d.splines[0].region, 2);
  EXPECT_EQ(d.splines[0].spline, 3);
  EXPECT_TRUE(d.splines[0].setInward);
  EXPECT_FALSE(d.splines[0].inwardContinuous);
  EXPECT_FALSE(d.splines[0].setOutward);
  EXPECT_TRUE(d.splines[1].outwardContinuous);
}

TEST(StrokesFile, ErrorsNameThePath)
{
  EXPECT_NE(ErrorOf("{\"strokes\": [").find("malformed JSON"), std::string::npos);
  EXPECT_NE(ErrorOf("[]").find("expected a JSON object"), std::string::npos);
  EXPECT_NE(ErrorOf("{}").find("strokes: missing"), std::string::npos);
  EXPECT_NE(
    ErrorOf(R"({"strokes": []})").find("strokes: expected at least one"), std::string::npos);
  EXPECT_NE(
    ErrorOf(R"({"strokes": [{"points": []}]})").find("strokes[0].points: expected at least"),
    std::string::npos);
  EXPECT_NE(ErrorOf(R"({"strokes": [{"points": [[1, 2]]}, {"points": [[1, 2], [3, "a"]]}]})")
              .find("strokes[1].points[1][1]: expected a number, got string"),
    std::string::npos);
  EXPECT_NE(ErrorOf(R"({"strokes": [{"points": [[1, 2, 3]]}]})")
              .find("strokes[0].points[0]: expected [x, y]"),
    std::string::npos);
  EXPECT_NE(ErrorOf(R"({"strokes": [{"points": [[1, 2]], "width": 3}]})")
              .find("strokes[0].width: unknown key"),
    std::string::npos);
  EXPECT_NE(
    ErrorOf(R"({"strokes": [{"points": [[1, 2]]}], "colour": 1})").find("colour: unknown key"),
    std::string::npos);
  EXPECT_NE(
    ErrorOf(
      R"({"strokes": [{"points": [[1, 2]]}], "splines": [{"region": 0, "spline": 0, "inward": "continuous"}]})")
      .find("splines[0].region: expected an integer from 1 to"),
    std::string::npos);
  EXPECT_NE(
    ErrorOf(
      R"({"strokes": [{"points": [[1, 2]]}], "splines": [{"region": 1, "spline": 0.5, "inward": "continuous"}]})")
      .find("splines[0].spline: expected an integer, got a fraction"),
    std::string::npos);
  EXPECT_NE(
    ErrorOf(
      R"({"strokes": [{"points": [[1, 2]]}], "splines": [{"region": 1, "spline": 0, "outward": "yes"}]})")
      .find("splines[0].outward: expected \"continuous\" or \"discontinuous\""),
    std::string::npos);
  EXPECT_NE(
    ErrorOf(R"({"strokes": [{"points": [[1, 2]]}], "splines": [{"region": 1, "spline": 0}]})")
      .find("splines[0]: expected \"inward\", \"outward\" or both"),
    std::string::npos);
  EXPECT_NE(
    ErrorOf(
      R"({"strokes": [{"points": [[1, 2]]}], "splines": [{"spline": 0, "inward": "continuous"}]})")
      .find("splines[0].region: missing"),
    std::string::npos);
  EXPECT_NE(ErrorOf(R"({"strokes": [{"points": [[1, 1e999]]}]})"), "");
}

TEST(StrokesFile, ReadingAFilePrefixesItsName)
{
  const std::string path =
    (std::filesystem::temp_directory_path() / "tfd-test-strokes-bad.json").string();
  {
    std::ofstream out(path);
    out << R"({"strokes": [{"points": [[1, "x"]]}]})";
  }
  try
  {
    tfd::ReadStrokesFile(path);
    ADD_FAILURE() << "no error";
  }
  catch (const tfd::Error& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": strokes[0].points[0][1]", 0), 0u) << e.what();
  }
  std::remove(path.c_str());
  EXPECT_THROW(tfd::ReadStrokesFile(path), tfd::Error);
}

TEST(StrokesFile, SplineChangesApplyOrNameTheMissingSpline)
{
  tfd::Segmentation s;
  s.boundaries.resize(1);
  s.boundaries[0].region = 1;
  s.boundaries[0].splines.resize(2);
  const tfd::StrokesDocument d = tfd::ParseStrokes(R"({"strokes": [{"points": [[1, 2]]}],
    "splines": [{"region": 1, "spline": 1, "inward": "discontinuous", "outward": "continuous"}]})");
  tfd::ApplySplineChanges(d.splines, s);
  EXPECT_TRUE(s.boundaries[0].splines[0].inwardContinuous);
  EXPECT_FALSE(s.boundaries[0].splines[0].outwardContinuous);
  EXPECT_FALSE(s.boundaries[0].splines[1].inwardContinuous);
  EXPECT_TRUE(s.boundaries[0].splines[1].outwardContinuous);
  EXPECT_EQ(s.boundaries[0].splines[1].Type(), tfd::LineSingularityType::Single);

  tfd::SplineContinuityChange missing;
  missing.region = 1;
  missing.spline = 2;
  missing.setInward = true;
  try
  {
    tfd::ApplySplineChanges({ missing }, s);
    ADD_FAILURE() << "no error";
  }
  catch (const tfd::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("region 1 has 2 splines, no spline 2"), std::string::npos)
      << e.what();
  }
  missing.region = 3;
  EXPECT_THROW(tfd::ApplySplineChanges({ missing }, s), tfd::Error);
}

} // namespace

// What tfd-designer saves: written and read back, the same strokes to the last bit and the same
// changes, and writing that again gives the same text.
TEST(StrokesFile, WrittenDocumentsReadBackExactly)
{
  tfd::StrokesDocument d;
  d.strokes.push_back({ { { 0.1 + 0.2, 1.0 / 3.0 }, { 255.5, -0.5 }, { 1e-300, 7.0 } } });
  d.strokes.push_back({ { { 12.0, 34.0 } } });
  tfd::SplineContinuityChange inward;
  inward.region = 2;
  inward.spline = 5;
  inward.setInward = true;
  inward.inwardContinuous = false;
  tfd::SplineContinuityChange both;
  both.setInward = both.setOutward = true;
  both.outwardContinuous = true;
  d.splines = { inward, both };
  const std::string text = tfd::WriteStrokes(d);
  const tfd::StrokesDocument back = tfd::ParseStrokes(text);
  ASSERT_EQ(back.strokes.size(), 2u);
  for (std::size_t s = 0; s < d.strokes.size(); ++s)
  {
    ASSERT_EQ(back.strokes[s].points.size(), d.strokes[s].points.size());
    for (std::size_t k = 0; k < d.strokes[s].points.size(); ++k)
    {
      EXPECT_EQ(back.strokes[s].points[k][0], d.strokes[s].points[k][0]);
      EXPECT_EQ(back.strokes[s].points[k][1], d.strokes[s].points[k][1]);
    }
  }
  ASSERT_EQ(back.splines.size(), 2u);
  EXPECT_EQ(back.splines[0].region, 2);
  EXPECT_EQ(back.splines[0].spline, 5);
  EXPECT_TRUE(back.splines[0].setInward);
  EXPECT_FALSE(back.splines[0].inwardContinuous);
  EXPECT_FALSE(back.splines[0].setOutward);
  EXPECT_TRUE(back.splines[1].setInward && back.splines[1].inwardContinuous);
  EXPECT_TRUE(back.splines[1].setOutward && back.splines[1].outwardContinuous);
  EXPECT_EQ(tfd::WriteStrokes(back), text);
  // Without changes there is no "splines" key.
  d.splines.clear();
  EXPECT_EQ(tfd::WriteStrokes(d).find("splines"), std::string::npos);
}
