"""`import tfd`: a surface remeshed along its curvature tensor, the polygons checked with numpy."""

import unittest

from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkTriangleFilter
from vtkmodules.util.numpy_support import vtk_to_numpy

import numpy as np

import tfd


def torus():
    shape = vtkParametricTorus()
    shape.SetRingRadius(1.0)
    shape.SetCrossSectionRadius(0.4)
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(shape)
    source.SetUResolution(100)
    source.SetVResolution(40)
    source.GenerateTextureCoordinatesOff()
    source.GenerateNormalsOff()
    clean = vtkCleanPolyData()  # the seam's points are repeated
    clean.SetInputConnection(source.GetOutputPort())
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(clean.GetOutputPort())
    triangles.Update()
    return triangles.GetOutput()


class Remeshing(unittest.TestCase):
    def test_torus_along_its_curvature_is_quads_on_the_torus(self):
        remesh = tfd.tfdAnisotropicRemeshing()
        remesh.SetInputData(torus())
        remesh.SetSpacing(0.07)
        remesh.Update()
        out = remesh.GetOutput()
        self.assertTrue(remesh.GetUsedCurvatureTensor())
        self.assertGreater(out.GetNumberOfPolys(), 1000)
        sides = vtk_to_numpy(out.GetCellData().GetArray("Sides"))
        self.assertAlmostEqual(remesh.GetQuadFraction(), float(np.mean(sides == 4)))
        self.assertGreaterEqual(remesh.GetQuadFraction(), 0.9)
        # On the torus: |(sqrt(x^2 + y^2) - R, z)| = r at every vertex.
        p = vtk_to_numpy(out.GetPoints().GetData())
        tube = np.hypot(np.hypot(p[:, 0], p[:, 1]) - 1.0, p[:, 2])
        self.assertLess(np.max(np.abs(tube - 0.4)), 0.005 * 2 * 1.4 * np.sqrt(2))

    def test_a_spacing_of_zero_is_refused(self):
        remesh = tfd.tfdAnisotropicRemeshing()
        remesh.SetInputData(torus())
        remesh.SetSpacing(0.0)
        remesh.GlobalWarningDisplayOff()
        remesh.Update()
        remesh.GlobalWarningDisplayOn()
        self.assertEqual(remesh.GetOutput().GetNumberOfCells(), 0)


if __name__ == "__main__":
    unittest.main()
