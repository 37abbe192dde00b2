"""Run by pvbatch (alone, or under mpiexec): a design's degenerate points and separatrices as the
plugin computes them, gathered on the first rank and written as JSON for distributed.py.

    [mpiexec -n N] pvbatch pieces.py DESIGN.json OUT.json [--separatrices]
"""
import json
import sys

import tfd_paraview  # first: ParaView's Python on the path

from paraview import servermanager


def main(design, out, lines=None):
    tfd_paraview.load_plugin()
    from paraview import simple

    field = simple.TFDDesignFile(FileName=design)
    points = simple.TFDDegeneratePoints(Input=field, Tensors=tfd_paraview.TENSORS)
    found = servermanager.Fetch(points)
    data = found.GetPointData()
    result = {"ranks": servermanager.ActiveConnection.GetNumberOfDataPartitions(),
              "points": [], "separatrices": []}
    for k in range(found.GetNumberOfPoints()):
        x = found.GetPoint(k)
        result["points"].append([data.GetArray("TensorIndex").GetValue(k),
                                 data.GetArray("Type").GetValue(k), x[0], x[1]])
    if not lines:
        with open(out, "w") as f:
            json.dump(result, f)
        return
    lines = servermanager.Fetch(simple.TFDSeparatrices(Input=field, DegeneratePoints=points,
                                                       Tensors=tfd_paraview.TENSORS))
    family = lines.GetCellData().GetArray("Family")
    ids = lines.GetLines().GetConnectivityArray()
    offsets = lines.GetLines().GetOffsetsArray()
    for c in range(lines.GetNumberOfLines()):
        begin, end = offsets.GetValue(c), offsets.GetValue(c + 1)
        xy = [lines.GetPoint(ids.GetValue(i))[:2] for i in range(begin, end)]
        result["separatrices"].append({"family": family.GetValue(c), "xy": xy})
    with open(out, "w") as f:
        json.dump(result, f)


if __name__ == "__main__":
    main(*sys.argv[1:])
