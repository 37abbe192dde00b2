"""Run by pvpython: every proxy of the TFD plugin created and run once, with its defaults and the
inputs it needs, on TFD's own files (label paraview). Each must give a non-empty output and no
error; then bad input (a 3D image, a field without tensors) must give the filter's error, not a
crash.

    pvpython every_filter.py DATA_DIR OUT_DIR
"""
import os
import sys

import tfd_paraview  # first: ParaView's Python on the path

from paraview import servermanager
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

data, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
tfd_paraview.load_plugin()
from paraview import simple  # noqa: E402

failures = []


def errors_of(proxy):
    """Updates the proxy's pipeline and returns the errors its algorithm reported (one process:
    the algorithm is the client side object)."""
    said = []

    @calldata_type(VTK_STRING)
    def record(caller, event, message):
        said.append(message.strip())

    algorithm = proxy.GetClientSideObject()
    for observed in (algorithm, algorithm.GetExecutive()):
        observed.AddObserver("ErrorEvent", record)
    proxy.UpdatePipeline()
    return " ".join(said)


def check(name, proxy, port=0, cells=False):
    said = errors_of(proxy)
    info = proxy.GetDataInformation(port)
    count = info.GetNumberOfCells() if cells else info.GetNumberOfPoints()
    if count == 0 or said:
        failures.append("%s: %d %s, %s" % (name, count, "cells" if cells else "points", said.strip()))
    else:
        print("%s: %d %s" % (name, count, "cells" if cells else "points"))


design = simple.TFDDesignFile(FileName=os.path.join(data, "Designs", "default.json"))
check("TFD Design File", design)
points = simple.TFDDegeneratePoints(Input=design)
check("TFD Degenerate Points", points)
check("TFD Separatrices", simple.TFDSeparatrices(Input=design), cells=True)
check("TFD Hyperstreamlines", simple.TFDHyperstreamlines(Input=design, Seeds=points), cells=True)
check("TFD Matrix Action", simple.TFDMatrixAction(Input=design))
region = [-3.0, -2.0, -1.0, -2.0, -1.0, 2.0, -3.0, 2.0]
check("TFD Region Smoothing", simple.TFDRegionSmoothing(Input=design, Region=region))
# A pair of opposite indices to cancel (ids as `tfd topology` lists them): the default design's
# wedge 2 and trisector 3.
check("TFD Point Movement", simple.TFDPointMovement(Input=design, PointId=0, Target=[-2.0, 0.5]))
check("TFD Pair Cancellation", simple.TFDPairCancellation(Input=design, PointIds=[2, 3]))
check("TFD IBFV Image", simple.TFDIBFVImage(Input=design, Size=[128, 96]))
sphere = simple.Triangulate(Input=simple.Sphere(ThetaResolution=24, PhiResolution=24))
check("TFD Curvature Tensor", simple.TFDCurvatureTensor(Input=sphere))
off = os.path.join(out, "tetrahedron.off")
with open(off, "w") as f:
    f.write("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
check("TFD OFF Mesh", simple.TFDOFFMesh(FileName=off), cells=True)

image = simple.PNGSeriesReader(FileNames=[os.path.join(data, "Images", "shapes.png")])
strokes_file = os.path.join(data, "Images", "shapes.json")
check("TFD Strokes File", simple.TFDStrokesFile(FileName=strokes_file, ImageHeight=240), cells=True)
check("TFD Image Edge Field", simple.TFDImageEdgeField(Input=image))
segmentation = simple.TFDStrokeSegmentation(Input=image, StrokesFileName=strokes_file)
check("TFD Stroke Segmentation", segmentation)
check("TFD Stroke Segmentation splines", segmentation, port=1, cells=True)
fields = {}
for label in ("TFDLineTensorField", "TFDUserTensorField", "TFDColorTensorField", "TFDCombinedTensorField"):
    fields[label] = getattr(simple, label)(Input=image, Regions=servermanager.OutputPort(segmentation, 0),
                                           Splines=servermanager.OutputPort(segmentation, 1),
                                           Strokes=servermanager.OutputPort(segmentation, 3))
    check(label, fields[label])
check("TFD Painterly Rendering", simple.TFDPainterlyRendering(Input=image, Field=fields["TFDLineTensorField"]))

# Bad input: the filter's error, an empty output, and the run goes on.
# A 3D image with a 9-component point array: the gradient of the gradient of the wavelet.
gradient = simple.Gradient(Input=simple.Wavelet(), ScalarArray=["POINTS", "RTData"])
hessian = simple.Gradient(Input=gradient, ScalarArray=["POINTS", "Gradient"], ResultArrayName="Hessian")
for name, source, tensors, expected in (
        ("a 3D image", hessian, ["POINTS", "Hessian"], "is 3D"),
        ("a field without tensors", simple.Plane(), ["POINTS", ""], "no point tensors")):
    said = errors_of(simple.TFDDegeneratePoints(Input=source, Tensors=tensors))
    if expected not in said:
        failures.append("TFD Degenerate Points on %s: no error (%s)" % (name, said.strip()))
    else:
        print("TFD Degenerate Points on %s: %s" % (name, said.strip()))

if failures:
    sys.exit("\n".join(failures))
print("every filter ran")
