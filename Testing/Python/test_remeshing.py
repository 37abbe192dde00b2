"""`import tfd`: a surface remeshed along its curvature tensor, the polygons checked with numpy."""

import unittest

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy

import numpy as np

import tfd


def torus(nu=100, nv=40, R=1.0, r=0.4):
    """The torus as a wrapped grid, two triangles a cell, facing out."""
    u, v = np.meshgrid(2 * np.pi * np.arange(nu) / nu, 2 * np.pi * np.arange(nv) / nv)
    xyz = np.stack([(R + r * np.cos(v)) * np.cos(u), (R + r * np.cos(v)) * np.sin(u),
                    r * np.sin(v)], axis=-1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv))
    a, b = j * nu + i, j * nu + (i + 1) % nu
    c, d = ((j + 1) % nv) * nu + (i + 1) % nu, ((j + 1) % nv) * nu + i
    triangles = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3),
                                np.stack([a, c, d], -1).reshape(-1, 3)])
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(xyz), deep=True))
    cells = vtkCellArray()
    offsets = np.arange(0, 3 * len(triangles) + 1, 3)
    cells.SetData(numpy_to_vtkIdTypeArray(offsets.astype(np.int64), deep=True),
                  numpy_to_vtkIdTypeArray(triangles.reshape(-1).astype(np.int64), deep=True))
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    return mesh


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
