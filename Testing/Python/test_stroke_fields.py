"""Stroke-field filters from Python: a stroke and an image in, a tensor field the topology
filters read unchanged out."""

import math
import unittest

import tfd
from polylines import polyline
from vtkmodules.vtkCommonCore import vtkCommand, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkImageData


def stripes(width, height, along):
    """An RGB image whose stripes run at angle `along` (world frame, y up)."""
    image = vtkImageData()
    image.SetDimensions(width, height, 1)
    rgb = vtkUnsignedCharArray()
    rgb.SetNumberOfComponents(3)
    rgb.SetNumberOfTuples(width * height)
    nx, ny = -math.sin(along), math.cos(along)
    for j in range(height):
        for i in range(width):
            v = 128 + 90 * math.sin(2 * math.pi * (nx * i + ny * j) / 10.0)
            rgb.SetTuple3(j * width + i, v, v, v)
    image.GetPointData().SetScalars(rgb)
    return image


def stroke(points):
    return polyline(points)


def angle(e, dx, dy):
    """Degrees between eigenvector e and direction (dx, dy), in [0, 90]."""
    return math.degrees(math.atan2(abs(e[0] * dy - e[1] * dx), abs(e[0] * dx + e[1] * dy)))


class StrokeFields(unittest.TestCase):
    def test_straight_stroke_field_has_no_degenerate_points(self):
        image = stripes(48, 32, 0.0)
        field = tfd.tfdUserTensorField()
        field.SetInputData(image)
        field.SetStrokesData(stroke([(10.0, 10.0), (30.0, 20.0)]))
        points = tfd.tfdDegeneratePoints()
        points.SetInputConnection(field.GetOutputPort())
        points.Update()
        out = field.GetOutput()
        major = out.GetPointData().GetArray("MajorEigenvector")
        worst = max(angle(major.GetTuple3(k), 2.0, 1.0) for k in range(out.GetNumberOfPoints()))
        self.assertLess(worst, 1e-4)
        self.assertEqual(points.GetOutput().GetNumberOfPoints(), 0)

    def test_colour_field_follows_the_stripes(self):
        along = math.radians(35.0)
        field = tfd.tfdColorTensorField()
        field.SetInputData(stripes(60, 60, along))
        field.Update()
        out = field.GetOutput()
        major = out.GetPointData().GetArray("MajorEigenvector")
        weight = out.GetPointData().GetArray("ColorWeight")
        lo, hi = weight.GetRange()
        self.assertGreaterEqual(lo, 0.0)
        # The coherence of clean stripes, less the contrast floor's share (0.1 of the mean).
        self.assertGreater(hi, 0.85)
        self.assertLessEqual(hi, 1.0)
        inner = [j * 60 + i for j in range(6, 54) for i in range(6, 54)]
        worst = max(angle(major.GetTuple3(k), math.cos(along), math.sin(along))
                    for k in inner if weight.GetValue(k) > 0.05)
        self.assertLess(worst, 2.0)

    def test_missing_strokes_is_an_error(self):
        messages = []
        field = tfd.tfdUserTensorField()
        field.SetInputData(stripes(16, 16, 0.0))
        field.AddObserver(vtkCommand.ErrorEvent, lambda obj, event: messages.append(event))
        field.GetExecutive().AddObserver(vtkCommand.ErrorEvent,
                                         lambda obj, event: messages.append(event))
        field.Update()
        self.assertTrue(messages)
        self.assertIsNone(field.GetOutput().GetPointData().GetTensors())


if __name__ == "__main__":
    unittest.main()
