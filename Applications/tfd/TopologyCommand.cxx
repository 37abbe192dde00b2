// tfd topology: a tensor field file -> its degenerate points and separatrices.
#include "Commands.h"

#include "CommandLine.h"
#include "FieldIO.h"
#include "FieldJob.h"
#include "tfdTensorArrays.h"

#include "Error.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace tfdcli
{

int Topology(const std::vector<std::string>& args)
{
  CommandLine cl("topology",
    "tfd topology FIELD.(vti|vtp) [-o POINTS.vtp] [--separatrices SEPS.vtp] [--no-cluster] [--json]",
    "Finds the degenerate points of a tensor field file (the Tensors contract of docs/arrays.md,\n"
    "or any point tensors), with their tensor index and type, and optionally traces the\n"
    "separatrices from its wedges, trisectors, saddles and negative higher-order points\n"
    "(docs/topology.md).");
  cl.Positional("FIELD", "a .vti image, or a .vtp planar triangle mesh or surface, with point tensors");
  cl.Option("-o", "--output", 1, "POINTS.vtp", "write the degenerate points (vertices with "
                                               "TensorIndex, Type, TypeName, CellId, ElementId)");
  cl.Option("", "--separatrices", 1, "SEPS.vtp",
    "trace the separatrices and write them (polylines with SeedPointId, Family, Termination)");
  cl.Option("", "--no-cluster", 0, "",
    "report every first-order point instead of merging clusters into higher-order points");
  cl.Option("", "--json", 0, "",
    "print {\"degenerate_points\": [{\"id\", \"type\", \"index\", \"x\", \"y\", (\"z\",) \"element\"}, ...], "
    "\"separatrices\": N}\n      instead of the summary (element: the design element whose "
    "centre the point is, -1 if induced;\n      N is null without --separatrices)");
  if (!cl.Parse(args))
  {
    return 0;
  }
  vtkSmartPointer<vtkDataSet> field = ReadField(cl.PositionalValue(0));
  // Separatrices are traced only when asked for: on a field with thousands of points they are
  // most of the work.
  const bool separatrices = cl.Has("--separatrices");
  const FieldTopology topology = ComputeTopology(field, !cl.Has("--no-cluster"), separatrices);
  if (cl.Has("--output"))
  {
    WriteField(topology.points, cl.Value("--output"));
  }
  if (separatrices)
  {
    WriteField(topology.separatrices, cl.Value("--separatrices"));
  }
  if (cl.Has("--json"))
  {
    vtkPolyData* p = topology.points;
    auto* names = vtkStringArray::SafeDownCast(p->GetPointData()->GetAbstractArray("TypeName"));
    vtkDataArray* index = p->GetPointData()->GetArray("TensorIndex");
    vtkDataArray* element = p->GetPointData()->GetArray(tfd::arrays::ElementId);
    nlohmann::ordered_json out;
    out["degenerate_points"] = nlohmann::ordered_json::array();
    for (vtkIdType k = 0; k < p->GetNumberOfPoints(); ++k)
    {
      double x[3];
      p->GetPoint(k, x);
      nlohmann::ordered_json point = { { "id", k }, { "type", names->GetValue(k) },
        { "index", index->GetTuple1(k) }, { "x", x[0] }, { "y", x[1] } };
      if (topology.surface)
      {
        point["z"] = x[2];
      }
      point["element"] = static_cast<int>(element->GetTuple1(k));
      out["degenerate_points"].push_back(point);
    }
    out["separatrices"] = topology.separatrices
      ? nlohmann::ordered_json(topology.separatrices->GetNumberOfLines())
      : nlohmann::ordered_json(nullptr);
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << "tfd topology " << cl.PositionalValue(0) << "\n";
  PrintTopologySummary(std::cout, topology);
  return 0;
}

} // namespace tfdcli
