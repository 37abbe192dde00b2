// tfd edit: matrix actions, region smoothing, pair cancellation and movement on a tensor field
// file (paper 1, VI-B).
#include "Commands.h"

#include "CommandLine.h"
#include "FieldIO.h"

#include "Region.h"

#include "tfdSurfaceFieldIO.h"

#include "tfdMatrixAction.h"
#include "tfdPairCancellation.h"
#include "tfdPointMovement.h"
#include "tfdRegionSmoothing.h"

#include "vtkDataSet.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <functional>
#include <iostream>

namespace tfdcli
{

int Edit(const std::vector<std::string>& args)
{
  CommandLine cl("edit",
    "tfd edit FIELD.(vti|vtp) (--rotate DEG | --reflect DEG | --smooth POLY.json | --cancel ID ID "
    "| --move ID X Y) [--radius R] [--region POLY.json] -o OUT\n"
    "          [--compress] [--double-derived]",
    "Edits a tensor field file and writes the result (same structure, the Tensors contract of\n"
    "docs/arrays.md; docs/editing.md). Rotating turns every eigenvector and keeps the indices of\n"
    "the degenerate points; reflecting negates them; neither moves them. Smoothing replaces the\n"
    "field inside a polygon by its harmonic fill, the values outside held fixed. Cancelling removes\n"
    "two degenerate points of opposite index and nothing else; moving puts one at (X, Y); both\n"
    "change a region that fades smoothly into the field around it. IDs are the ids\n"
    "`tfd topology` prints. A polygon file is a JSON array of [x, y] points, or\n"
    "{\"polygon\": [[x, y], ...]}. On a surface field (.vtp, docs/surfaces.md) the polygon is a\n"
    "closed polyline of [x, y, z] points on the surface and the edit encloses the patch it cuts\n"
    "off; --move takes the target's z with --z.");
  cl.Positional("FIELD", "a .vti image, or a .vtp planar triangle mesh or surface with point tensors");
  cl.Option("-o", "--output", 1, "OUT", "the edited field (.vti or .vtp, as the input; required)");
  cl.Option("", "--rotate", 1, "DEG", "turn the eigenvectors by DEG degrees counterclockwise");
  cl.Option("", "--reflect", 1, "DEG", "mirror the eigenvectors in the line at DEG / 2 degrees");
  cl.Option("", "--smooth", 1, "POLY.json", "smooth inside this polygon");
  cl.Option("", "--cancel", 2, "ID ID", "cancel these two degenerate points (ids of tfd topology)");
  cl.Option("", "--move", 3, "ID X Y", "move this degenerate point to (X, Y)");
  cl.Option("", "--z", 1, "Z", "with --move on a surface: the target's z");
  cl.Option("", "--radius", 1, "R",
    "with --cancel or --move: change a region of at least this radius around the points");
  cl.Option("", "--region", 1, "POLY.json", "rotate or reflect inside this polygon only");
  cl.Option("", "--iterations", 1, "N",
    "with --smooth: N Gauss-Seidel sweeps instead of the exact harmonic fill");
  cl.Option("", "--uniform", 0, "", "with --smooth: uniform instead of cotangent weights");
  DeclareFieldFileOptions(cl);
  if (!cl.Parse(args))
  {
    return 0;
  }
  const int actions = cl.Has("--rotate") + cl.Has("--reflect") + cl.Has("--smooth") +
    cl.Has("--cancel") + cl.Has("--move");
  if (actions != 1)
  {
    throw UsageError{ "give exactly one of --rotate, --reflect, --smooth, --cancel, --move" };
  }
  if ((cl.Has("--cancel") || cl.Has("--move")) &&
    (cl.Has("--region") || cl.Has("--iterations") || cl.Has("--uniform")))
  {
    throw UsageError{ "--region, --iterations and --uniform do not go with --cancel or --move" };
  }
  cl.Require("--output");
  double radius = 0.0;
  if (cl.Has("--radius"))
  {
    if (!cl.Has("--cancel") && !cl.Has("--move"))
    {
      throw UsageError{ "--radius goes with --cancel or --move" };
    }
    radius = cl.DoubleValue("--radius", 0); // the edit says what it cannot use
  }
  if (cl.Has("--smooth") && cl.Has("--region"))
  {
    throw UsageError{ "--smooth takes its polygon itself; --region is for --rotate and --reflect" };
  }
  vtkSmartPointer<vtkDataSet> field = ReadField(cl.PositionalValue(0));
  const bool surface = tfd::IsSurface(field);
  if (cl.Has("--z") && !(surface && cl.Has("--move")))
  {
    throw UsageError{ "--z goes with --move on a surface field" };
  }
  if (surface && cl.Has("--move") && !cl.Has("--z"))
  {
    throw UsageError{ "the field is on a surface: give the target's z with --z" };
  }
  // A region polygon: [x, y] points in the plane, a closed polyline of [x, y, z] on a surface.
  const auto addRegion = [surface](tfdFieldEdit* e, const std::string& path) {
    if (surface)
    {
      for (const auto& p : tfd::LoadSurfacePolygon(path))
      {
        e->AddRegionSurfacePoint(p[0], p[1], p[2]);
      }
      return;
    }
    for (const auto& p : tfd::LoadPolygon(path))
    {
      e->AddRegionPoint(p[0], p[1]);
    }
  };
  vtkSmartPointer<tfdFieldEdit> edit;
  std::string done;
  std::function<vtkIdType()> changed; // points changed, for --cancel and --move
  if (cl.Has("--cancel"))
  {
    auto cancel = vtkSmartPointer<tfdPairCancellation>::New();
    cancel->SetPointIds(
      cl.IntValue("--cancel", 0, 0, 1 << 30), cl.IntValue("--cancel", 1, 0, 1 << 30));
    cancel->SetMinimumRadius(radius);
    edit = cancel;
    changed = [cancel]() { return cancel->GetChangedPoints(); };
    done = "cancelled degenerate points " + cl.Values("--cancel")[0] + " and " +
      cl.Values("--cancel")[1];
  }
  else if (cl.Has("--move"))
  {
    auto move = vtkSmartPointer<tfdPointMovement>::New();
    move->SetPointId(cl.IntValue("--move", 0, 0, 1 << 30));
    move->SetTarget(cl.DoubleValue("--move", 1), cl.DoubleValue("--move", 2));
    if (surface)
    {
      move->SetSurfaceTarget(
        cl.DoubleValue("--move", 1), cl.DoubleValue("--move", 2), cl.DoubleValue("--z", 0));
    }
    move->SetMinimumRadius(radius);
    edit = move;
    changed = [move]() { return move->GetChangedPoints(); };
    done = "moved degenerate point " + cl.Values("--move")[0] + " to (" + cl.Values("--move")[1] +
      ", " + cl.Values("--move")[2] + (surface ? ", " + cl.Value("--z") : std::string()) + ")";
  }
  else if (cl.Has("--smooth"))
  {
    auto smooth = vtkSmartPointer<tfdRegionSmoothing>::New();
    if (cl.Has("--iterations"))
    {
      smooth->SetIterations(cl.IntValue("--iterations", 0, 1, 1000000));
    }
    if (cl.Has("--uniform"))
    {
      smooth->SetWeightsToUniform();
    }
    addRegion(smooth, cl.Value("--smooth"));
    edit = smooth;
    done = "smoothed inside " + cl.Value("--smooth");
  }
  else
  {
    if (cl.Has("--iterations") || cl.Has("--uniform"))
    {
      throw UsageError{ "--iterations and --uniform go with --smooth" };
    }
    auto action = vtkSmartPointer<tfdMatrixAction>::New();
    const bool rotate = cl.Has("--rotate");
    const double degrees = cl.DoubleValue(rotate ? "--rotate" : "--reflect", 0);
    action->SetAction(rotate ? tfdMatrixAction::ROTATE : tfdMatrixAction::REFLECT);
    action->SetAngle(degrees * 3.14159265358979323846 / 180.0);
    if (cl.Has("--region"))
    {
      addRegion(action, cl.Value("--region"));
    }
    edit = action;
    done = std::string(rotate ? "rotated by " : "reflected at ") + cl.Value(rotate ? "--rotate" : "--reflect") +
      " degrees" + (cl.Has("--region") ? " inside " + cl.Value("--region") : "");
  }
  edit->SetInputData(field);
  UpdateOrThrow(edit, "cannot edit the field");
  WriteField(edit->GetOutputDataObject(0), cl.Value("--output"), FieldFileOptionsOf(cl));
  std::cout << "tfd edit " << cl.PositionalValue(0) << "\n  " << done << "\n";
  if (changed)
  {
    std::cout << "  changed     " << changed() << " points\n";
  }
  std::cout << "  wrote       " << cl.Value("--output") << "\n";
  return 0;
}

} // namespace tfdcli
