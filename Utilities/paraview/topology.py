"""The topology of a design file computed by the ParaView plugin, printed as `tfd topology --json`.

    pvpython Utilities/paraview/topology.py DESIGN.json [--resolution NX NY] [--plugin TFD.so]
    mpiexec -n N pvbatch Utilities/paraview/topology.py DESIGN.json [...]

Runs TFD Design File -> TFD Degenerate Points -> TFD Separatrices and prints, on the first rank,
the JSON that `tfd field DESIGN.json -o f.vti && tfd topology f.vti --separatrices s.vtp --json`
prints: the degenerate points in the order the serial run finds them (each piece's points in row
order, the pieces in rank order, as the field is split in slabs of rows) and the number of
separatrices. On several ranks positions may differ from the serial ones in their last bits (a
piece's grid starts at its own first row). The plugin is TFD_PARAVIEW_PLUGIN, --plugin, or the build tree's
(build-paraview/, docs/paraview.md).
"""
import argparse
import json
import sys

import tfd_paraview  # first: ParaView's Python on the path

from paraview import servermanager


def topology(design, resolution=None, plugin=None):
    """The dictionary `tfd topology --json` prints for the design's field."""
    tfd_paraview.load_plugin(plugin)
    from paraview import simple

    field = simple.TFDDesignFile(FileName=design)
    if resolution:
        field.Resolution = resolution
    points = simple.TFDDegeneratePoints(Input=field, Tensors=tfd_paraview.TENSORS)
    separatrices = simple.TFDSeparatrices(Input=field, DegeneratePoints=points,
                                          Tensors=tfd_paraview.TENSORS)
    found = servermanager.Fetch(points)
    lines = servermanager.Fetch(separatrices)
    if found is None or lines is None:
        raise SystemExit("topology.py: the pipeline failed (see the errors above)")
    data = found.GetPointData()
    names, index, element = (data.GetAbstractArray(n) for n in ("TypeName", "TensorIndex", "ElementId"))
    out = {"degenerate_points": []}
    for k in range(found.GetNumberOfPoints()):
        x = found.GetPoint(k)
        out["degenerate_points"].append({"id": k, "type": names.GetValue(k),
                                         "index": index.GetValue(k), "x": x[0], "y": x[1],
                                         "element": int(element.GetValue(k))})
    out["separatrices"] = lines.GetNumberOfLines()
    return out


def main(argv):
    parser = argparse.ArgumentParser(prog="topology.py", description=__doc__.splitlines()[0])
    parser.add_argument("design", help="a design file (.json)")
    parser.add_argument("--resolution", nargs=2, type=int, metavar=("NX", "NY"),
                        help="the grid, instead of the design's own")
    parser.add_argument("--plugin", help="the plugin library (TFD.so)")
    args = parser.parse_args(argv)
    print(json.dumps(topology(args.design, args.resolution, args.plugin), indent=2))


if __name__ == "__main__":
    main(sys.argv[1:])
