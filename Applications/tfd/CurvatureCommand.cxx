// tfd curvature: a triangle surface -> its curvature tensor as a surface field.
#include "Commands.h"

#include "CommandLine.h"
#include "FieldIO.h"
#include "FieldJob.h"
#include "Picture.h"
#include "tfdCurvatureTensor.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <iostream>

namespace tfdcli
{

int Curvature(const std::vector<std::string>& args)
{
  CommandLine cl("curvature",
    "tfd curvature MESH -o FIELD.vtp [--picture OUT.png] [--width W] [--compress]\n"
    "          [--double-derived]",
    "Estimates the curvature tensor of a triangle surface at every vertex (Rusinkiewicz 2004)\n"
    "and writes it as a surface field (docs/arrays.md): the shape operator as Tensors, its\n"
    "eigenvectors (major: the direction of the larger principal curvature), Anisotropy (k1 - k2)\n"
    "and PrincipalCurvatures (k1, k2). Prints the surface, the curvature ranges and the\n"
    "umbilics (the field's degenerate points).");
  cl.Positional("MESH", "a triangle surface (.off, .ply, .obj, .stl, .vtp, .vtk)");
  cl.Option("-o", "--output", 1, "FIELD.vtp", "the curvature field (required)");
  cl.Option("", "--picture", 1, "OUT.png",
    "also render the field's lines of curvature and umbilics (needs a display)");
  cl.Option("", "--width", 1, "W", "picture width in pixels (default 900)");
  DeclareFieldFileOptions(cl);
  if (!cl.Parse(args))
  {
    return 0;
  }
  cl.Require("--output");
  if (cl.Has("--picture"))
  {
    RequireDisplay();
  }
  PictureOptions picture;
  if (cl.Has("--width"))
  {
    picture.width = cl.IntValue("--width", 0, 64, 8192);
  }
  const std::string path = cl.PositionalValue(0);
  vtkSmartPointer<vtkPolyData> mesh = ReadMesh(path);
  vtkNew<tfdCurvatureTensor> curvature;
  curvature->SetInputData(mesh);
  UpdateOrThrow(curvature, "cannot estimate the curvature of " + path);
  vtkPolyData* field = curvature->GetOutput();
  WriteField(field, cl.Value("--output"), FieldFileOptionsOf(cl));

  std::cout << "tfd curvature " << path << "\n";
  std::cout << "  surface     " << field->GetNumberOfPoints() << " vertices, "
            << field->GetNumberOfPolys() << " triangles\n";
  vtkDataArray* k = field->GetPointData()->GetArray("PrincipalCurvatures");
  double k1[2], k2[2];
  k->GetRange(k1, 0);
  k->GetRange(k2, 1);
  std::cout << "  curvature   k1 from " << k1[0] << " to " << k1[1] << ", k2 from " << k2[0]
            << " to " << k2[1] << "\n";
  const FieldTopology topology =
    cl.Has("--picture") ? PictureTopology(field) : ComputeTopology(field, true, false);
  PrintTopologySummary(std::cout, topology);
  std::cout << "  wrote       " << cl.Value("--output");
  if (cl.Has("--picture"))
  {
    picture.degeneratePoints = topology.points;
    picture.separatrices = topology.separatrices;
    RenderSurfacePicture(field, FieldLines(field, false), cl.Value("--picture"), picture);
    std::cout << ", " << cl.Value("--picture");
  }
  std::cout << "\n";
  return 0;
}

} // namespace tfdcli
