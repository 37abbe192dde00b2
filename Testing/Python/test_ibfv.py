"""IBFV from Python: the CPU filter (picture, frames, colour, bad input) and the mapper."""

import math
import unittest

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkImageData

import numpy
import tfd


def uniform_field(angle, n=21):
    """A field whose major eigenvector is at `angle` everywhere (one regular element, no decay)."""
    design = tfd.tfdDesign()
    design.SetResolution(n, n)
    design.SetDecay(0.0)
    design.AddRegularElement(0.0, 0.0, math.cos(angle), math.sin(angle), 1.0)
    field = tfd.tfdDesignField()
    field.SetDesign(design)
    return design, field


def picture(ibfv):
    out = ibfv.GetOutput()
    w, h, _ = out.GetDimensions()
    return vtk_to_numpy(out.GetPointData().GetScalars()).reshape(h, w).astype(float)


class IBFVImage(unittest.TestCase):
    def test_streaks_follow_a_uniform_field(self):
        # Along the streaks the picture changes less than across them (the ratio is about 0.5
        # here, 2 if the streaks ran across the field).
        for degrees in (0.0, 30.0, 90.0, 135.0):
            with self.subTest(degrees=degrees):
                _, field = uniform_field(math.radians(degrees))
                ibfv = tfd.tfdIBFVImage()
                ibfv.SetInputConnection(field.GetOutputPort())
                ibfv.SetSize(128, 128)
                ibfv.Update()
                g = picture(ibfv)
                gy, gx = numpy.gradient(g)
                a = math.radians(degrees)
                along = numpy.abs(gx * math.cos(a) + gy * math.sin(a))[20:-20, 20:-20].mean()
                across = numpy.abs(-gx * math.sin(a) + gy * math.cos(a))[20:-20, 20:-20].mean()
                self.assertLess(along, 0.7 * across)

    def test_frames_seed_and_colour(self):
        _, field = uniform_field(0.4)
        ibfv = tfd.tfdIBFVImage()
        ibfv.SetInputConnection(field.GetOutputPort())
        ibfv.SetSize(64, 48)
        ibfv.Update()
        self.assertEqual(ibfv.GetOutput().GetDimensions(), (64, 48, 1))
        first = picture(ibfv)
        ibfv.SetFrame(3)
        ibfv.Update()
        self.assertFalse(numpy.array_equal(first, picture(ibfv)))
        ibfv.SetFrame(0)
        ibfv.Update()
        self.assertTrue(numpy.array_equal(first, picture(ibfv)))
        ibfv.SetSeed(9)
        ibfv.Update()
        self.assertFalse(numpy.array_equal(first, picture(ibfv)))
        ibfv.ColorByAnisotropyOn()
        ibfv.Update()
        self.assertEqual(ibfv.GetOutput().GetPointData().GetScalars().GetNumberOfComponents(), 3)

    def test_a_field_without_tensors_is_an_error(self):
        plain = vtkImageData()
        plain.SetDimensions(8, 8, 1)
        ibfv = tfd.tfdIBFVImage()
        ibfv.SetInputData(plain)
        errors = []
        ibfv.AddObserver(vtkCommand.ErrorEvent, lambda obj, event: errors.append(event))
        ibfv.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda obj, event: None)
        ibfv.Update()
        self.assertTrue(errors)
        self.assertEqual(ibfv.GetOutput().GetNumberOfPoints(), 0)


class IBFVMapper(unittest.TestCase):
    def test_renders_and_animates_like_the_filter(self):
        from vtkmodules.vtkFiltersCore import vtkTriangleFilter
        from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
        from vtkmodules.vtkRenderingCore import (vtkActor, vtkRenderer, vtkRenderWindow,
                                                 vtkWindowToImageFilter)
        import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

        _, field = uniform_field(0.7)
        surface = vtkDataSetSurfaceFilter()
        surface.SetInputConnection(field.GetOutputPort())
        triangles = vtkTriangleFilter()
        triangles.SetInputConnection(surface.GetOutputPort())
        mapper = tfd.tfdIBFVMapper()
        mapper.SetInputConnection(triangles.GetOutputPort())
        mapper.ScalarVisibilityOff()
        mapper.SetSize(64, 64)
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().LightingOff()
        renderer = vtkRenderer()
        renderer.AddActor(actor)
        camera = renderer.GetActiveCamera()
        camera.ParallelProjectionOn()
        camera.SetPosition(0, 0, 10)
        camera.SetFocalPoint(0, 0, 0)
        camera.SetParallelScale(1.0)
        window = vtkRenderWindow()
        window.SetOffScreenRendering(1)
        window.SetMultiSamples(0)
        window.SetSize(64, 64)
        window.AddRenderer(renderer)
        window.Render()
        renderer.ResetCameraClippingRange()
        if not tfd.tfdIBFVMapper.IsSupported(window):
            self.skipTest("this OpenGL context cannot render into floating point textures")
        window.Render()
        window.Render()
        self.assertEqual(mapper.GetFrame(), 2)
        grab = vtkWindowToImageFilter()
        grab.SetInput(window)
        grab.ReadFrontBufferOff()
        grab.ShouldRerenderOff()
        grab.Update()
        rgb = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())[:, 0].astype(float)
        # The frame buffer is the CPU filter's frame 2 of the same surface.
        ibfv = tfd.tfdIBFVImage()
        ibfv.SetInputConnection(triangles.GetOutputPort())
        ibfv.SetSize(64, 64)
        ibfv.SetFrame(2)
        ibfv.Update()
        cpu = picture(ibfv).ravel()
        self.assertLess(numpy.abs(rgb - cpu).mean(), 0.01 * 255)


if __name__ == "__main__":
    unittest.main()
