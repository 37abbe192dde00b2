"""Editing filters from Python: a matrix action and region smoothing in one pipeline."""

import unittest

import tfd


def types_of(algorithm):
    """The sorted type names of the degenerate points of an algorithm's output field."""
    points = tfd.tfdDegeneratePoints()
    points.SetInputConnection(algorithm.GetOutputPort())
    points.Update()
    out = points.GetOutput()
    names = out.GetPointData().GetAbstractArray("TypeName")
    return sorted(names.GetValue(k) for k in range(out.GetNumberOfPoints()))


class Editing(unittest.TestCase):
    def test_rotate_then_smooth(self):
        design = tfd.tfdDesign()
        design.LoadDefault()
        field = tfd.tfdDesignField()
        field.SetDesign(design)

        smooth = tfd.tfdRegionSmoothing()
        smooth.SetInputConnection(field.GetOutputPort())
        for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            smooth.AddRegionPoint(x, y)

        rotate = tfd.tfdMatrixAction()
        rotate.SetInputConnection(smooth.GetOutputPort())
        rotate.SetAngle(1.5707963267948966)  # centers become nodes

        self.assertEqual(types_of(rotate), ["node", "node", "trisector", "trisector"])

    def test_region_by_point_ids(self):
        design = tfd.tfdDesign()
        design.LoadDefault()
        field = tfd.tfdDesignField()
        field.SetDesign(design)
        field.Update()
        image = field.GetOutput()
        smooth = tfd.tfdRegionSmoothing()
        smooth.SetInputConnection(field.GetOutputPort())
        for k in range(image.GetNumberOfPoints()):
            x, y, _ = image.GetPoint(k)
            if abs(x) <= 1 and abs(y) <= 1:
                smooth.AddRegionPointId(k)
        self.assertGreater(smooth.GetNumberOfRegionPointIds(), 100)
        # The same square as a polygon: the extra trisector-wedge pair between the centers goes.
        self.assertEqual(types_of(smooth), ["center", "center", "trisector", "trisector"])


if __name__ == "__main__":
    unittest.main()
