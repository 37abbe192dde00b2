// Fuzz target: the design file (Filters/Core/Design/DesignFile.cxx), and what `tfd field` does
// with a design it accepted: write it back (which must read back the same), sample the field on
// the design's domain and replay its edits there.
#include "FuzzTarget.h"

#include "BasisField.h"
#include "DesignFile.h"
#include "FieldEdits.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <string>
#include <vector>

namespace
{
// The harness bounds the work per input, not what TFD accepts: the domain is sampled at most
// 12 x 12 and a smoothing runs at most 50 sweeps, so an input takes milliseconds.
constexpr int MaximumSide = 12;
constexpr int MaximumIterations = 50;

void SampleAndEdit(const tfd::Design& design)
{
  tfd::Domain domain = design.domain;
  for (int& n : domain.resolution)
  {
    n = std::min(n, MaximumSide);
  }
  const tfd::Grid grid = tfd::DomainGrid(domain);
  const std::size_t n = static_cast<std::size_t>(grid.size[0]) * grid.size[1];
  std::vector<double> mu(n, 0.0), u(n), v(n);
  const tfd::BasisField field(design);
  const tfd::GridSampler sampler(field, grid);
  sampler.EvaluateRows(0, grid.size[1], u.data(), v.data());
  // A mesh field evaluates point by point: the corners of the domain.
  const auto& b = domain.bounds;
  const double corners[8] = { b[0], b[2], b[1], b[2], b[0], b[3], b[1], b[3] };
  double cu[4], cv[4];
  field.EvaluatePoints(corners, 4, 2, cu, cv);

  std::vector<tfd::FieldEdit> edits = design.edits;
  for (tfd::FieldEdit& e : edits)
  {
    e.iterations = std::min(e.iterations, MaximumIterations);
  }
  const tfd::TriangleMesh mesh = tfd::TriangleMesh::FromGrid(grid);
  // An edit that cannot apply says why (tfdDesignField reports it); only a crash is a bug.
  tfd::ApplyEdits(edits, mesh, mu.data(), u.data(), v.data());
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  tfd::fuzz::Run([&] {
    const tfd::Design design = tfd::ParseDesign(text);
    const std::string written = tfd::WriteDesign(design);
    const tfd::Design again = tfd::fuzz::Accepted(
      "ParseDesign(WriteDesign(design))", [&] { return tfd::ParseDesign(written); });
    tfd::fuzz::Check(
      tfd::WriteDesign(again) == written, "a design does not read back as it was written");
    tfd::TotalIndex(design);
    tfd::fuzz::Accepted("sampling the design", [&] { SampleAndEdit(design); });
  });
  return 0;
}
