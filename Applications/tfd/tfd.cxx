// tfd: the Tensor Field Design command line. `tfd --help` lists the commands.
#include "CommandLine.h"
#include "Commands.h"
#include "FieldIO.h"

#include "Error.h"

#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace
{
struct Command
{
  const char* name;
  int (*run)(const std::vector<std::string>&);
  const char* summary;
};

const Command Commands[] = {
  { "demo", tfdcli::Demo, "sample the embedded default design; write design, field and picture" },
  { "field", tfdcli::Field, "sample a design file onto its grid or a mesh; write the field" },
  { "topology", tfdcli::Topology, "degenerate points and separatrices of a field file" },
  { "render", tfdcli::Render, "an IBFV picture of a design or field file, with its topology" },
  { "edit", tfdcli::Edit, "rotate, reflect, smooth a field file; cancel or move degenerate points" },
  { "strokes", tfdcli::Strokes, "design a field from strokes over an image (line singularities)" },
  { "edge-field", tfdcli::EdgeField, "the edge field of an image (paper 1's TIEF or VIEF)" },
  { "curvature", tfdcli::Curvature, "the curvature tensor of a triangle surface, as a field" },
  { "hatch", tfdcli::Hatch, "a pen-and-ink sketch of a surface: hatching along its curvature" },
  { "paint", tfdcli::Paint, "a painting of an image with brush strokes along a field" },
  { "remesh", tfdcli::Remesh, "a quad-dominant remeshing of a surface along a field's lines" },
};

void PrintHelp(std::ostream& os)
{
  os << "usage: tfd <command> [options]\n\n"
        "TFD, the Tensor Field Design toolkit: design 2D symmetric tensor fields from design\n"
        "elements (wedges, trisectors, nodes, centers, saddles, any order N, regular elements),\n"
        "find and edit their topology, write them as VTK files for ParaView, and picture them.\n"
        "\ncommands:\n";
  for (const Command& c : Commands)
  {
    os << "  " << c.name << std::string(10 - std::string(c.name).size(), ' ') << c.summary
       << "\n";
  }
  os << "\n`tfd <command> --help` explains a command's options. Exit status: 0 on success, 1 when\n"
        "the work failed (the reason is printed), 2 for a usage error.\n";
}
} // namespace

int main(int argc, char* argv[])
{
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help")
  {
    PrintHelp(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version")
  {
    std::cout << "tfd " << TFD_VERSION << "\n";
    return 0;
  }
  tfdcli::QuietVTKOutput();
  for (const Command& c : Commands)
  {
    if (args[0] == c.name)
    {
      try
      {
        return c.run(std::vector<std::string>(args.begin() + 1, args.end()));
      }
      catch (const tfdcli::UsageError& e)
      {
        std::cerr << "tfd " << c.name << ": " << e.message << "\n(see `tfd " << c.name
                  << " --help`)\n";
        return 2;
      }
      catch (const tfd::Error& e)
      {
        std::cerr << "tfd " << c.name << ": error: " << e.what() << "\n";
        return 1;
      }
      catch (const std::bad_alloc&)
      {
        std::cerr << "tfd " << c.name << ": error: out of memory\n";
        return 1;
      }
      catch (const std::exception& e)
      {
        std::cerr << "tfd " << c.name << ": error: " << e.what() << "\n";
        return 1;
      }
    }
  }
  std::cerr << "tfd: unknown command '" << args[0] << "'\n\n";
  PrintHelp(std::cerr);
  return 2;
}
