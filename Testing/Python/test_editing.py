"""Editing filters from Python: a matrix action and region smoothing in one pipeline."""

import unittest

import tfd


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

        points = tfd.tfdDegeneratePoints()
        points.SetInputConnection(rotate.GetOutputPort())
        points.Update()
        out = points.GetOutput()
        names = out.GetPointData().GetAbstractArray("TypeName")
        found = sorted(names.GetValue(k) for k in range(out.GetNumberOfPoints()))
        self.assertEqual(found, ["node", "node", "trisector", "trisector"])


if __name__ == "__main__":
    unittest.main()
