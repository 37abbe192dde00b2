#!/usr/bin/env python3
"""Renders the pictures of docs/strokes.md's field half with tfd's own filters: for an image and
its strokes file from Data/Images, the line, user, colour and combined fields as evenly spaced
hyperstreamlines of their major eigenvector over the image (the designed line direction), the
three combining weights as one colour image (red w_L, green w_U, blue w_C), and paper 1's TIEF
and VIEF of the same image.

    xvfb-run -a env PYTHONPATH=build/lib/python3.11/dist-packages \\
        /usr/bin/python3 Utilities/field_pictures.py shapes 80 3 docs/images
"""

import os
import sys

import tfd
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper

# The segmentation pictures' offscreen renderer: the image, faded, under the actors.
from segmentation_pictures import render, segment


def lines(field, colour=(1.0, 1.0, 1.0)):
    """Evenly spaced hyperstreamlines of the field's major eigenvector."""
    trace = tfd.tfdHyperstreamlines()
    trace.SetInputData(field)
    trace.SetSeedingToEvenlySpaced()
    trace.SetSeparation(5.0)
    trace.StopAtDegeneratePointsOff()
    trace.Update()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(trace.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*colour)
    actor.GetProperty().SetLineWidth(1.5)
    actor.SetPosition(0, 0, 0.1)
    return actor


def weights_image(field):
    """An RGB image of the weights: red w_L, green w_U, blue w_C."""
    out = vtkImageData()
    out.CopyStructure(field)
    n = field.GetNumberOfPoints()
    rgb = vtkUnsignedCharArray()
    rgb.SetNumberOfComponents(3)
    rgb.SetNumberOfTuples(n)
    arrays = [field.GetPointData().GetArray(name)
              for name in ("LineWeight", "UserWeight", "ColorWeight")]
    for k in range(n):
        rgb.SetTuple3(k, *(255 * a.GetValue(k) for a in arrays))
    out.GetPointData().SetScalars(rgb)
    return out


def main(name, tau, gamma, folder):
    image, seg, strokes_path = segment(name, tau, gamma)

    # The strokes as polydata in world coordinates, for the user and combined fields.
    stroke_lines = stroke_polydata(strokes_path, image)

    fields = {
        "line": tfd.tfdLineTensorField(),
        "user": tfd.tfdUserTensorField(),
        "color": tfd.tfdColorTensorField(),
        "combined": tfd.tfdCombinedTensorField(),
    }
    for stage, f in fields.items():
        f.SetInputData(image)
        f.SetRegionsConnection(seg.GetOutputPort(0))
        f.SetSplinesConnection(seg.GetOutputPort(1))
        f.SetStrokesData(stroke_lines)
        f.Update()
        render(image, [lines(f.GetOutput())],
               os.path.join(folder, "%s-%s-field.png" % (name, stage)), scale=2)
    render(weights_image(fields["combined"].GetOutput()), [],
           os.path.join(folder, "%s-weights.png" % name), scale=2)

    for kind, setter in (("tief", "SetKindToTensor"), ("vief", "SetKindToVector")):
        edge = tfd.tfdImageEdgeField()
        edge.SetInputData(image)
        getattr(edge, setter)()
        edge.Update()
        render(image, [lines(edge.GetOutput())], os.path.join(folder, "%s-%s.png" % (name, kind)),
               scale=2)


def stroke_polydata(path, image):
    """The strokes file's polylines in the image's world coordinates (y up: row flip)."""
    import json
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    with open(path) as f:
        document = json.load(f)
    height = image.GetDimensions()[1]
    origin, spacing = image.GetOrigin(), image.GetSpacing()
    points = vtkPoints()
    cells = vtkCellArray()
    for stroke in document["strokes"]:
        cells.InsertNextCell(len(stroke["points"]))
        for x, y in stroke["points"]:
            cells.InsertCellPoint(points.InsertNextPoint(
                origin[0] + spacing[0] * x, origin[1] + spacing[1] * (height - 1 - y), 0.0))
    out = vtkPolyData()
    out.SetPoints(points)
    out.SetLines(cells)
    return out


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4])
