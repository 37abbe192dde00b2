"""Topology filters from Python: degenerate points, separatrices, hyperstreamlines."""

import unittest

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

import tfd
from files import write_and_read


def field_of(*elements, resolution=81):
    design = tfd.tfdDesign()
    design.SetResolution(resolution, resolution)
    for kind, x, y in elements:
        design.AddElement(kind, x, y)
    field = tfd.tfdDesignField()
    field.SetDesign(design)
    return design, field


class DegeneratePoints(unittest.TestCase):
    def test_types_indices_and_file(self):
        design, field = field_of(("wedge", -0.5, 0.1), ("trisector", 0.45, -0.2))
        points = tfd.tfdDegeneratePoints()
        points.SetInputConnection(field.GetOutputPort())
        out = write_and_read(
            points.GetOutputPort(), vtkXMLPolyDataWriter(), vtkXMLPolyDataReader(), "points.vtp")
        names = out.GetPointData().GetAbstractArray("TypeName")
        index = out.GetPointData().GetArray("TensorIndex")
        found = sorted((names.GetValue(k), index.GetValue(k)) for k in range(out.GetNumberOfPoints()))
        self.assertEqual(found, [("trisector", -0.5), ("wedge", 0.5)])
        # Moving an element moves its point: the pipeline re-executes.
        design.SetDecay(4.0)
        design.SetElementCenter(0, -0.2, 0.3)
        points.Update()
        out = points.GetOutput()
        # (The sum of the two basis fields pulls the wedge a little towards the trisector.)
        near = [k for k in range(out.GetNumberOfPoints())
                if abs(out.GetPoint(k)[0] + 0.2) < 0.1 and abs(out.GetPoint(k)[1] - 0.3) < 0.1]
        self.assertEqual(len(near), 1)

    def test_separatrices_and_hyperstreamlines(self):
        _, field = field_of(("trisector", 0.05, -0.03))
        seps = tfd.tfdSeparatrices()
        seps.SetInputConnection(field.GetOutputPort())
        seps.TraceMinorOff()
        seps.Update()
        self.assertEqual(seps.GetOutput().GetNumberOfLines(), 3)
        family = seps.GetOutput().GetCellData().GetArray("Family")
        self.assertEqual({family.GetValue(k) for k in range(3)}, {0})

        lines = tfd.tfdHyperstreamlines()
        lines.SetInputConnection(field.GetOutputPort())
        lines.SetSeedingToEvenlySpaced()
        lines.SetSeparation(0.15)
        lines.Update()
        self.assertGreater(lines.GetOutput().GetNumberOfLines(), 5)


if __name__ == "__main__":
    unittest.main()
