"""The whole TFD pipeline on a design's field, distributed, written as ParaView's parallel files.

    mpiexec -n N pvbatch Utilities/paraview/pipeline.py DESIGN.json [--resolution NX NY]
        [--no-separatrices] -o DIR

Writes DIR/field.pvti (each rank's piece of the field), DIR/degenerate_points.pvtp (each rank's
points, by the owner rule of docs/paraview.md) and DIR/separatrices.pvtp (each rank's share of
the lines; every rank holds the whole field for them, so leave them out where it does not fit).
"""
import argparse
import os
import sys

import tfd_paraview  # first: ParaView's Python on the path


def main(argv):
    parser = argparse.ArgumentParser(prog="pipeline.py", description=__doc__.splitlines()[0])
    parser.add_argument("design")
    parser.add_argument("--resolution", nargs=2, type=int, metavar=("NX", "NY"))
    parser.add_argument("--no-separatrices", action="store_true")
    parser.add_argument("-o", "--output", required=True, metavar="DIR")
    args = parser.parse_args(argv)
    tfd_paraview.load_plugin()
    from paraview import simple

    os.makedirs(args.output, exist_ok=True)
    field = simple.TFDDesignFile(FileName=args.design)
    if args.resolution:
        field.Resolution = args.resolution
        field.MaximumNumberOfPoints = max(field.MaximumNumberOfPoints[0],
                                          args.resolution[0] * args.resolution[1])
    points = simple.TFDDegeneratePoints(Input=field, Tensors=tfd_paraview.TENSORS)
    outputs = [(field, "field.pvti", simple.XMLPImageDataWriter),
               (points, "degenerate_points.pvtp", simple.XMLPPolyDataWriter)]
    if not args.no_separatrices:
        outputs.append((simple.TFDSeparatrices(Input=field, DegeneratePoints=points,
                                          Tensors=tfd_paraview.TENSORS),
                        "separatrices.pvtp", simple.XMLPPolyDataWriter))
    for proxy, name, writer in outputs:
        w = writer(Input=proxy, FileName=os.path.join(args.output, name))
        w.UpdatePipeline()
        print("wrote", os.path.join(args.output, name))


if __name__ == "__main__":
    main(sys.argv[1:])
