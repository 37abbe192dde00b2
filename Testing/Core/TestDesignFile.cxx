// Design files: what reads, what round-trips, and the error each malformed document gets.
#include "AtomicFile.h"
#include "DefaultDesign.h"
#include "DesignFile.h"
#include "Error.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace
{
namespace fs = std::filesystem;

std::string Wrap(const std::string& elements, const std::string& extra = "")
{
  return R"({"format": "tfd-design", "version": 1, )" + extra + R"("elements": [)" + elements +
    "]}";
}

// The message ParseDesign throws for a document, or "" if it parses.
std::string ErrorOf(const std::string& json)
{
  try
  {
    tfd::ParseDesign(json);
  }
  catch (const tfd::Error& e)
  {
    return e.what();
  }
  return "";
}

TEST(DesignFile, ReadsEveryKey)
{
  const tfd::Design d = tfd::ParseDesign(R"({
    "format": "tfd-design", "version": 1, "name": "n",
    "domain": {"bounds": [-2, 3, -1, 4], "resolution": [20, 30]},
    "decay": 0.5,
    "elements": [
      {"type": "wedge", "center": [1, 2], "rotation": 0.5, "scale": 2, "decay": 3, "twist": 0.1},
      {"type": "regular", "center": [0, 0], "direction": [0, 1], "magnitude": 4},
      {"type": "order", "center": [0, 1], "order": 5, "matrix": [[1, 2], [3, 4]]}
    ],
    "edits": []})");
  EXPECT_EQ(d.name, "n");
  EXPECT_EQ(d.domain.bounds[1], 3.0);
  EXPECT_EQ(d.domain.resolution[1], 30);
  EXPECT_EQ(d.decay, 0.5);
  ASSERT_EQ(d.elements.size(), 3u);
  EXPECT_EQ(d.elements[0].type, tfd::ElementType::Wedge);
  EXPECT_EQ(d.elements[0].center[1], 2.0);
  EXPECT_EQ(d.elements[0].rotation, 0.5);
  EXPECT_EQ(d.elements[0].scale, 2.0);
  EXPECT_EQ(*d.elements[0].decay, 3.0);
  EXPECT_EQ(d.elements[0].twist, 0.1);
  EXPECT_EQ(d.elements[1].direction[1], 1.0);
  EXPECT_EQ(d.elements[1].magnitude, 4.0);
  EXPECT_FALSE(d.elements[1].decay.has_value());
  EXPECT_EQ(d.elements[2].order, 5);
  EXPECT_EQ(d.elements[2].matrix[2], 3.0);
}

TEST(DesignFile, DefaultsAreDocumented)
{
  const tfd::Design d = tfd::ParseDesign(Wrap(R"({"type": "center"})"));
  EXPECT_EQ(d.domain.bounds[0], -1.0);
  EXPECT_EQ(d.domain.resolution[0], 256);
  EXPECT_EQ(d.decay, 1.0);
  EXPECT_EQ(d.elements[0].center[0], 0.0);
  EXPECT_EQ(d.elements[0].rotation, 0.0);
  EXPECT_EQ(d.elements[0].scale, 1.0);
}

TEST(DesignFile, EditsRoundTrip)
{
  const tfd::Design d = tfd::ParseDesign(R"({"format": "tfd-design", "version": 1,
    "elements": [{"type": "wedge"}],
    "edits": [{"type": "rotate", "angle": 0.5},
              {"type": "reflect", "angle": 0.1, "region": [[0, 0], [1, 0], [0, 1]]},
              {"type": "smooth", "region": [[0, 0], [1, 0], [0, 1]], "iterations": 3, "weights": "uniform"},
              {"type": "cancel", "points": [[0, 0], [1, 1]]},
              {"type": "move", "point": [0, 0], "target": [0.5, 0.25], "radius": 0.3}]})");
  ASSERT_EQ(d.edits.size(), 5u);
  EXPECT_EQ(d.edits[0].type, tfd::EditType::Rotate);
  EXPECT_EQ(d.edits[1].region.size(), 3u);
  EXPECT_EQ(d.edits[2].iterations, 3);
  EXPECT_TRUE(d.edits[2].uniform);
  EXPECT_EQ(d.edits[3].second[1], 1.0);
  EXPECT_EQ(d.edits[4].second[0], 0.5);
  EXPECT_EQ(d.edits[3].radius, 0.0); // any size
  EXPECT_EQ(d.edits[4].radius, 0.3);
  EXPECT_EQ(tfd::WriteDesign(tfd::ParseDesign(tfd::WriteDesign(d))), tfd::WriteDesign(d));
}

TEST(DesignFile, RoundTrips)
{
  const tfd::Design d = tfd::ParseDesign(tfd::DefaultDesignJSON());
  const tfd::Design again = tfd::ParseDesign(tfd::WriteDesign(d));
  EXPECT_EQ(tfd::WriteDesign(again), tfd::WriteDesign(d));
  EXPECT_EQ(again.elements.size(), 5u);
  EXPECT_DOUBLE_EQ(tfd::TotalIndex(again), 1.0);
}

TEST(DesignFile, CombineReadsAndRoundTrips)
{
  EXPECT_EQ(tfd::ParseDesign(Wrap(R"({"type": "node"})")).combine, tfd::Combination::Sum);
  const tfd::Design d = tfd::ParseDesign(Wrap(R"({"type": "node"})", R"("combine": "exact", )"));
  EXPECT_EQ(d.combine, tfd::Combination::Exact);
  EXPECT_EQ(tfd::ParseDesign(tfd::WriteDesign(d)).combine, tfd::Combination::Exact);
  EXPECT_NE(tfd::WriteDesign(d).find(R"("combine": "exact")"), std::string::npos);
  // A plain sum writes no key: files written before "combine" existed read back unchanged.
  EXPECT_EQ(tfd::WriteDesign(tfd::ParseDesign(Wrap(R"({"type": "node"})"))).find("combine"),
    std::string::npos);
}

TEST(DesignFile, SurfaceDesignsReadAndRoundTrip)
{
  const tfd::Design d = tfd::ParseDesign(R"({
    "format": "tfd-design", "version": 1, "combine": "exact",
    "domain": {"surface": "bunny.off"},
    "input": {"field": "curvature", "weight": 0.5},
    "elements": [
      {"type": "center", "center": [1, 2, 3], "reference": [0, 0, 1], "rotation": 0.5},
      {"type": "regular", "center": [0, 0, 1], "direction": [0, 1, 1]}
    ]})");
  EXPECT_TRUE(tfd::IsSurfaceDesign(d));
  EXPECT_EQ(d.domain.surface, "bunny.off");
  ASSERT_TRUE(d.input.has_value());
  EXPECT_EQ(d.input->weight, 0.5);
  EXPECT_EQ(d.elements[0].worldCenter[2], 3.0);
  EXPECT_EQ((*d.elements[0].reference)[2], 1.0);
  EXPECT_FALSE(d.elements[1].reference.has_value());
  EXPECT_EQ(d.elements[1].worldDirection[2], 1.0);
  const std::string written = tfd::WriteDesign(d);
  EXPECT_EQ(tfd::WriteDesign(tfd::ParseDesign(written)), written);
  EXPECT_EQ(written.find("bounds"), std::string::npos);
  EXPECT_FALSE(tfd::IsSurfaceDesign(tfd::ParseDesign(Wrap(R"({"type": "node"})"))));
}

TEST(DesignFile, OneElementReadsAsInADesignAndRoundTrips)
{
  // Every element of a design written alone and read back is the element written in the design.
  const tfd::Design d = tfd::ParseDesign(tfd::DefaultDesignJSON());
  for (const tfd::DesignElement& e : d.elements)
  {
    tfd::Design alone;
    alone.elements = { tfd::ParseDesignElement(tfd::WriteDesignElement(e)) };
    tfd::Design original;
    original.elements = { e };
    EXPECT_EQ(tfd::WriteDesign(alone), tfd::WriteDesign(original));
  }
  const tfd::DesignElement order = tfd::ParseDesignElement(
    R"({"type": "order", "center": [1, 2], "order": 3, "matrix": [[1, 0], [0, -1]]})");
  EXPECT_EQ(order.order, 3);
  EXPECT_DOUBLE_EQ(order.matrix[3], -1.0);
  EXPECT_DOUBLE_EQ(order.center[1], 2.0);
  // The same checks as in a design, under the caller's path.
  auto errorOf = [](const std::string& json) {
    try
    {
      tfd::ParseDesignElement(json, "actions[3].element");
    }
    catch (const tfd::Error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(errorOf(R"({"type": "wedge", "direction": [1, 0]})")
              .find("actions[3].element.direction: unknown key for a wedge element"),
    std::string::npos);
  EXPECT_NE(errorOf(R"({"type": "wedge", )").find("actions[3].element: malformed JSON"),
    std::string::npos);
  EXPECT_NE(errorOf(R"({"type": "regular", "direction": [0, 0]})").find("actions[3].element"),
    std::string::npos);
}

struct BadCase
{
  const char* json;
  const char* message; // a part of the error the user must see
};

class BadDesign : public ::testing::TestWithParam<BadCase>
{
};

TEST_P(BadDesign, IsRejectedWithItsPath)
{
  const std::string message = ErrorOf(GetParam().json);
  ASSERT_FALSE(message.empty()) << GetParam().json;
  EXPECT_NE(message.find(GetParam().message), std::string::npos) << message;
}

const BadCase BadCases[] = {
  { R"({"format": "tfd-design", "version": 1, "elements": [)", "malformed JSON" },
  { "", "malformed JSON" },
  { "[1, 2]", "expected a JSON object" },
  { R"({"version": 1, "elements": []})", "format: expected \"tfd-design\"" },
  { R"({"format": "tfd-design", "elements": []})", "version: missing" },
  { R"({"format": "tfd-design", "version": 2, "elements": []})", "version: 2 is newer" },
  { R"({"format": "tfd-design", "version": 1})", "elements: expected an array" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "colour": 1})",
    "colour: unknown key" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "edits": [{"rotate": 1}]})",
    "edits[0].type: expected a string" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "edits": [{"type": "twirl"}]})",
    "edits[0].type: unknown edit type 'twirl'" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "edits": [{"type": "smooth"}]})",
    "edits[0].region: missing" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "edits": [{"type": "rotate"}]})",
    "edits[0].angle: missing" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "edits": [{"type": "rotate", "angle": 1, "region": [[0, 0], [1, 1]]}]})",
    "edits[0].region: expected a polygon" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "edits": [{"type": "cancel", "points": [[0, 0]]}]})",
    "edits[0].points: expected [[x1, y1], [x2, y2]]" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "edits": [{"type": "move", "point": [0, 0], "target": [1, 1], "speed": 2}]})",
    "edits[0].speed: unknown key for a move edit" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "edits": [{"type": "cancel", "points": [[0, 0], [1, 1]], "radius": -0.5}]})",
    "edits[0].radius: expected 0 or more" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "edits": [{"type": "move", "point": [0, 0], "target": [1, 1], "radius": "wide"}]})",
    "edits[0].radius: expected a number, got string" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "decay": -1})",
    "decay: expected a number >= 0" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "decay": "fast"})",
    "decay: expected a number, got string" },
  { R"({"format": "tfd-design", "version": 1, "elements": [{"type": "wedge"}, {"center": [0, 0]}]})",
    "elements[1].type: expected a string" },
  { R"({"format": "tfd-design", "version": 1, "elements": [{"type": "vortex"}]})",
    "elements[0].type: unknown element type 'vortex'" },
  { R"({"format": "tfd-design", "version": 1, "elements": [{"type": "wedge", "center": [0]}]})",
    "elements[0].center: expected an array of 2 numbers, got an array of 1" },
  { R"({"format": "tfd-design", "version": 1, "elements": [{"type": "wedge", "center": [0, "a"]}]})",
    "elements[0].center[1]: expected a number, got string" },
  { R"({"format": "tfd-design", "version": 1, "elements": [{"type": "wedge", "rotaton": 1}]})",
    "elements[0].rotaton: unknown key for a wedge element" },
  { R"({"format": "tfd-design", "version": 1, "elements": [{"type": "wedge", "direction": [1, 0]}]})",
    "elements[0].direction: unknown key for a wedge element" },
  { R"({"format": "tfd-design", "version": 1, "elements": [{"type": "regular", "direction": [0, 0]}]})",
    "elements[0]: direction must not be the zero vector" },
  { R"({"format": "tfd-design", "version": 1, "elements": [{"type": "order", "order": 0}]})",
    "elements[0].order: expected an integer from 1 to 64" },
  { R"({"format": "tfd-design", "version": 1, "elements": [{"type": "order", "order": 2.5}]})",
    "elements[0].order: expected an integer, got a fractional number" },
  { R"({"format": "tfd-design", "version": 1, "elements": [{"type": "order", "matrix": [[1, 2], [2, 4]]}]})",
    "elements[0]: matrix must have full rank" },
  { R"({"format": "tfd-design", "version": 1, "elements": [{"type": "node", "decay": -2}]})",
    "elements[0].decay" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "domain": {"bounds": [1, 0, 0, 1]}})",
    "domain: bounds must satisfy xmin < xmax" },
  // Found by fuzzing (Testing/Fuzz/regressions/DesignFile): finite bounds whose width overflows,
  // and bounds so close that the spacing rounds to zero, gave grids of NaN or coincident points.
  { R"({"format": "tfd-design", "version": 1, "elements": [], "domain": {"bounds": [-1e308, 1e308, 0, 1]}})",
    "domain: bounds must span a width and height below 1.8e308" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "domain": {"bounds": [0, 1, 0, 5e-324], "resolution": [2, 3]}})",
    "domain: bounds [0, 1, 0, 4.94066e-324] are too close together for 2 x 3 points" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "domain": {"resolution": [100000, 100000]}})",
    "exceeds the limit" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "domain": {"resolution": [1, 10]}})",
    "domain.resolution[0]: expected an integer from 2" },
  { R"({"format": "tfd-design", "version": 1, "elements": [], "domain": {"resolution": [1e300, 10]}})",
    "domain.resolution[0]: expected an integer" },
  { R"({"format": "tfd-design", "version": 1, "elements": [{"type": "wedge", "scale": 1e999}]})",
    "malformed JSON" },
  { R"({"format": "tfd-design", "version": 1, "combine": "exakt", "elements": []})",
    "combine: unknown combination 'exakt' (expected \"sum\" or \"exact\")" },
  { R"({"format": "tfd-design", "version": 1, "combine": 1, "elements": []})",
    "combine: expected a string, got number" },
  { R"({"format": "tfd-design", "version": 1, "combine": "exact", "elements": [{"type": "node"}, {"type": "wedge"}]})",
    "elements: elements 0 and 1 are both singular at (0, 0)" },
  // Surface designs.
  { R"({"format": "tfd-design", "version": 1, "domain": {"surface": "m.off"}, "elements": [{"type": "wedge", "center": [0, 0]}]})",
    "elements[0].center: expected an array of 3 numbers, got an array of 2" },
  { R"({"format": "tfd-design", "version": 1, "domain": {"surface": "m.off", "bounds": [0, 1, 0, 1]}, "elements": []})",
    "domain.bounds: unknown key for a surface domain" },
  { R"({"format": "tfd-design", "version": 1, "domain": {"surface": ""}, "elements": []})",
    "domain.surface: expected the path of a mesh file" },
  { R"({"format": "tfd-design", "version": 1, "elements": [{"type": "wedge", "reference": [1, 0, 0]}]})",
    "elements[0].reference: unknown key for a wedge element" },
  { R"({"format": "tfd-design", "version": 1, "domain": {"surface": "m.off"}, "elements": [{"type": "wedge", "reference": [0, 0, 0]}]})",
    "elements[0].reference: expected a direction, not zero" },
  { R"({"format": "tfd-design", "version": 1, "input": {"field": "curvature"}, "elements": []})",
    "input: an input field needs a surface domain" },
  { R"({"format": "tfd-design", "version": 1, "domain": {"surface": "m.off"}, "input": {"field": "curvatur"}, "elements": []})",
    "input.field: expected \"curvature\"" },
  { R"({"format": "tfd-design", "version": 1, "domain": {"surface": "m.off"}, "elements": [], "edits": [{"type": "smooth", "region": [[0, 0], [1, 0], [1, 1]]}]})",
    "edits[0].region[0]: expected an array of 3 numbers, got an array of 2" },
  { R"({"format": "tfd-design", "version": 1, "domain": {"surface": "m.off"}, "elements": [], "edits": [{"type": "cancel", "points": [[0, 0], [1, 0]]}]})",
    "edits[0].points[0]: expected an array of 3 numbers, got an array of 2" },
  { R"({"format": "tfd-design", "version": 1, "domain": {"surface": "m.off"}, "combine": "exact", "elements": [{"type": "node", "center": [1, 0, 0]}, {"type": "wedge", "center": [1, 0, 0]}]})",
    "elements: elements 0 and 1 are both singular at (1, 0, 0)" },
};

INSTANTIATE_TEST_SUITE_P(Documents, BadDesign, ::testing::ValuesIn(BadCases));

class DesignFileOnDisk : public ::testing::Test
{
protected:
  void SetUp() override
  {
    this->Dir = fs::temp_directory_path() /
      ("tfd-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(this->Dir);
    fs::create_directories(this->Dir);
  }
  void TearDown() override { fs::remove_all(this->Dir); }
  std::size_t FileCount() const
  {
    return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(this->Dir), fs::directory_iterator()));
  }
  fs::path Dir;
};

TEST_F(DesignFileOnDisk, SaveIsAtomicAndLeavesNoTemporaryFile)
{
  const tfd::Design d = tfd::ParseDesign(tfd::DefaultDesignJSON());
  const std::string path = (this->Dir / "design.json").string();
  tfd::SaveDesign(d, path);
  tfd::SaveDesign(d, path); // replacing an existing file
  EXPECT_EQ(this->FileCount(), 1u);
  EXPECT_EQ(tfd::WriteDesign(tfd::LoadDesign(path)), tfd::WriteDesign(d));
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::others_read, fs::perms::others_read);
}

TEST_F(DesignFileOnDisk, FailedSaveKeepsTheOldFile)
{
  const std::string path = (this->Dir / "design.json").string();
  tfd::WriteFileAtomically(path, "old");
  fs::permissions(this->Dir, fs::perms::owner_read | fs::perms::owner_exec);
  const bool writable = std::ofstream((this->Dir / "probe").string()).good(); // root ignores modes
  if (!writable)
  {
    EXPECT_THROW(tfd::WriteFileAtomically(path, "new"), tfd::Error);
    EXPECT_EQ(tfd::ReadFile(path), "old");
  }
  fs::permissions(this->Dir, fs::perms::owner_all);
  fs::remove(this->Dir / "probe");
  // A directory that does not exist fails before anything is written.
  EXPECT_THROW(tfd::SaveDesign(tfd::Design(), (this->Dir / "no/such/dir.json").string()), tfd::Error);
  EXPECT_EQ(this->FileCount(), 1u);
}

TEST_F(DesignFileOnDisk, UnreadableFilesNameThePath)
{
  const std::string missing = (this->Dir / "missing.json").string();
  try
  {
    tfd::LoadDesign(missing);
    FAIL();
  }
  catch (const tfd::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos);
  }
  EXPECT_THROW(tfd::LoadDesign(this->Dir.string()), tfd::Error); // a directory
  const std::string bad = (this->Dir / "bad.json").string();
  tfd::WriteFileAtomically(bad, "{\"format\": \"tfd-design\", \"version\": 1, \"elements\": 3}");
  try
  {
    tfd::LoadDesign(bad);
    FAIL();
  }
  catch (const tfd::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find(bad + ": elements: expected an array"), std::string::npos)
      << e.what();
  }
}

} // namespace
