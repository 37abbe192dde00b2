"""Stroke segmentation from Python: an image and a stroke in, regions, splines and key points
out; bad input reported as a VTK error."""

import unittest

import tfd
from polylines import polyline
from vtkmodules.vtkCommonCore import vtkCommand, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkImageData

W, H = 96, 80


def in_disk(x, y_down):
    return (x - 48) ** 2 + (y_down - 40) ** 2 <= 25 ** 2


def disk_image():
    image = vtkImageData()
    image.SetDimensions(W, H, 1)
    grey = vtkUnsignedCharArray()
    grey.SetName("grey")
    grey.SetNumberOfTuples(W * H)
    for j in range(H):
        for x in range(W):
            grey.SetValue(j * W + x, 240 if in_disk(x, H - 1 - j) else 15)
    image.GetPointData().SetScalars(grey)
    return image


def stroke(points_down):
    """A polyline given in pixel coordinates (y down), in the image's world frame (y up)."""
    return polyline([(x, H - 1 - y) for x, y in points_down])


class StrokeSegmentation(unittest.TestCase):
    def test_disk_region_and_splines(self):
        seg = tfd.tfdStrokeSegmentation()
        seg.SetImageData(disk_image())
        seg.SetStrokesData(stroke([(38, 40), (58, 40)]))
        seg.SetTau(120)
        seg.Update()
        ids = seg.GetRegionOutput().GetPointData().GetArray("RegionId")
        both = either = 0
        for j in range(H):
            for x in range(W):
                a = ids.GetValue(j * W + x) == 1
                b = in_disk(x, H - 1 - j)
                both += a and b
                either += a or b
        self.assertGreaterEqual(both / either, 0.95)

        splines = seg.GetSplineOutput()
        self.assertGreater(splines.GetNumberOfCells(), 4)
        names = splines.GetCellData().GetAbstractArray("TypeName")
        self.assertEqual({names.GetValue(k) for k in range(names.GetNumberOfValues())},
                         {"single"})
        # Every spline point lies within a pixel of the disk's edge.
        for p in range(splines.GetNumberOfPoints()):
            x, y, _ = splines.GetPoint(p)
            r = ((x - 48) ** 2 + ((H - 1 - y) - 40) ** 2) ** 0.5
            self.assertLessEqual(abs(r - 25.5), 1.0)
        boundaries = seg.GetBoundaryOutput()
        self.assertEqual(boundaries.GetNumberOfLines(), 1)
        self.assertEqual(boundaries.GetNumberOfVerts(), splines.GetNumberOfCells())

    def test_tau_must_be_positive(self):
        seg = tfd.tfdStrokeSegmentation()
        errors = []
        seg.AddObserver(vtkCommand.ErrorEvent, lambda obj, event: errors.append(event))
        seg.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda obj, event: None)
        seg.SetImageData(disk_image())
        seg.SetStrokesData(stroke([(38, 40), (58, 40)]))
        seg.SetTau(0.0)
        seg.Update()
        self.assertTrue(errors)
        self.assertEqual(seg.GetSplineOutput().GetNumberOfCells(), 0)


if __name__ == "__main__":
    unittest.main()
