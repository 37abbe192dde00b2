"""`import tfd` from the system Python: a design -> field -> file pipeline and back."""

import os
import subprocess
import tempfile
import unittest

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLImageDataWriter
from vtkmodules.util.numpy_support import vtk_to_numpy

import numpy as np

import tfd
from files import write_and_read


def wedge_design():
    design = tfd.tfdDesign()
    design.SetBounds(-1.0, 1.0, -1.0, 1.0)
    design.SetResolution(33, 33)
    design.SetDecay(0.5)
    design.AddElement("wedge", 0.1, -0.2)
    return design


class DesignFieldPipeline(unittest.TestCase):
    def test_write_and_read_back(self):
        field = tfd.tfdDesignField()
        field.SetDesign(wedge_design())
        image = write_and_read(
            field.GetOutputPort(), vtkXMLImageDataWriter(), vtkXMLImageDataReader(), "field.vti")
        self.assertEqual(image.GetDimensions(), (33, 33, 1))
        pd = image.GetPointData()
        self.assertEqual(pd.GetTensors().GetName(), "Tensors")
        tensors = vtk_to_numpy(pd.GetTensors()).reshape(-1, 3, 3)
        major = vtk_to_numpy(pd.GetArray("MajorEigenvector"))
        points = np.array([image.GetPoint(k) for k in range(image.GetNumberOfPoints())])

        # The wedge of eq. (6): T = exp(-d r^2) [[x, y], [y, -x]] about its center.
        x = points[:, 0] - 0.1
        y = points[:, 1] + 0.2
        w = np.exp(-0.5 * (x * x + y * y))
        np.testing.assert_allclose(tensors[:, 0, 0], w * x, atol=1e-12)
        np.testing.assert_allclose(tensors[:, 0, 1], w * y, atol=1e-12)
        np.testing.assert_allclose(tensors[:, 1, 1], -w * x, atol=1e-12)
        np.testing.assert_array_equal(tensors[:, 2, :], 0.0)
        # Its major eigenvector sits at half the polar angle.
        half = 0.5 * np.arctan2(y, x)
        cross = np.abs(major[:, 0] * np.sin(half) - major[:, 1] * np.cos(half))
        self.assertLess(cross[np.hypot(x, y) > 1e-9].max(), 1e-9)

    def test_design_strings_and_errors(self):
        design = tfd.tfdDesign()
        design.LoadDefault()
        self.assertEqual(design.GetNumberOfElements(), 5)
        self.assertEqual(design.GetTotalIndex(), 1.0)
        text = design.WriteString()
        again = tfd.tfdDesign()
        self.assertTrue(again.ReadString(text))
        self.assertEqual(again.WriteString(), text)

        errors = []
        again.AddObserver(vtkCommand.ErrorEvent, lambda obj, evt: errors.append(evt))
        self.assertFalse(again.ReadString('{"format": "tfd-design", "version": 1, "elements": 3}'))
        self.assertIn("elements: expected an array", again.GetLastError())
        self.assertEqual(again.GetNumberOfElements(), 5)
        self.assertTrue(errors)

    def test_progress_events(self):
        field = tfd.tfdDesignField()
        design = wedge_design()
        design.SetResolution(256, 256)
        field.SetDesign(design)
        seen = []
        field.AddObserver(vtkCommand.ProgressEvent, lambda obj, evt: seen.append(obj.GetProgress()))
        field.Update()
        self.assertGreaterEqual(len(seen), 10)
        self.assertEqual(seen[-1], 1.0)


class CommandLine(unittest.TestCase):
    def test_demo_picture_is_not_blank(self):
        exe = os.environ.get("TFD_EXECUTABLE")
        if not exe or not os.environ.get("DISPLAY"):
            self.skipTest("needs the tfd executable and an X display (run under xvfb-run -a)")
        from vtkmodules.vtkIOImage import vtkPNGReader

        with tempfile.TemporaryDirectory() as tmp:
            result = subprocess.run([exe, "demo", "-o", tmp, "--width", "400"],
                                    capture_output=True, text=True, timeout=120)
            self.assertEqual(result.returncode, 0, result.stderr)
            reader = vtkPNGReader()
            reader.SetFileName(os.path.join(tmp, "field.png"))
            reader.Update()
            png = reader.GetOutput()
            self.assertEqual(png.GetDimensions()[0], 400)
            pixels = vtk_to_numpy(png.GetPointData().GetScalars()).astype(float)
            dark = (pixels[:, :3].mean(axis=1) < 80).mean()
            # Glyph lines cover a few percent of the picture: neither blank nor flooded.
            self.assertGreater(dark, 0.02)
            self.assertLess(dark, 0.5)


if __name__ == "__main__":
    unittest.main()
