"""The Python stroke pipeline of docs/strokes.md builds the very field `tfd strokes` writes: the
strokes file goes into tfdStrokeSegmentation, whose strokes output feeds the field."""

import os
import subprocess
import tempfile
import unittest

import numpy
import tfd
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLImageDataReader

IMAGES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data", "Images")
COMPARED = ("Tensors", "MajorEigenvector", "MinorEigenvector", "Anisotropy", "LineWeight",
            "UserWeight", "ColorWeight", "RegionId")
# Written in single precision (docs/arrays.md, "Field files"): the file holds the doubles rounded.
SINGLE = ("MajorEigenvector", "MinorEigenvector", "Anisotropy")


def documented_field(image, strokes, tau, gamma):
    """The pipeline as docs/strokes.md shows it."""
    reader = vtkPNGReader()
    reader.SetFileName(image)
    seg = tfd.tfdStrokeSegmentation()
    seg.SetInputConnection(reader.GetOutputPort())
    seg.SetStrokesFileName(strokes)
    seg.SetTau(tau)
    seg.SetGamma(gamma)
    field = tfd.tfdCombinedTensorField()
    field.SetInputConnection(reader.GetOutputPort())
    field.SetRegionsConnection(seg.GetOutputPort(0))
    field.SetSplinesConnection(seg.GetOutputPort(1))
    field.SetStrokesConnection(seg.GetOutputPort(3))
    field.Update()
    return field.GetOutput()


def command_line_field(exe, image, strokes, tau, gamma, directory):
    out = os.path.join(directory, "field.vti")
    result = subprocess.run([exe, "strokes", image, strokes, "-o", out, "--tau", str(tau),
                             "--gamma", str(gamma)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, universal_newlines=True, timeout=300)
    if result.returncode != 0:
        raise AssertionError("tfd strokes failed: " + result.stderr)
    reader = vtkXMLImageDataReader()
    reader.SetFileName(out)
    reader.Update()
    return reader.GetOutput()


class StrokesPipeline(unittest.TestCase):
    def check_same_field(self, name, tau, gamma):
        exe = os.environ.get("TFD_EXECUTABLE")
        if not exe:
            self.skipTest("needs the tfd executable (TFD_EXECUTABLE, as ctest sets it)")
        image = os.path.join(IMAGES, name + ".png")
        strokes = os.path.join(IMAGES, name + ".json")
        ours = documented_field(image, strokes, tau, gamma)
        with tempfile.TemporaryDirectory() as tmp:
            theirs = command_line_field(exe, image, strokes, tau, gamma, tmp)
        self.assertEqual(ours.GetDimensions(), theirs.GetDimensions())
        for array in COMPARED:
            a = ours.GetPointData().GetArray(array)
            b = theirs.GetPointData().GetArray(array)
            self.assertIsNotNone(a, array)
            self.assertIsNotNone(b, array)
            a, b = vtk_to_numpy(a), vtk_to_numpy(b)
            if array in SINGLE:
                self.assertEqual(b.dtype, numpy.float32, array)
                a = a.astype(numpy.float32)
            self.assertEqual(a.shape, b.shape, array)
            # The same filters on the same pixels: the same bits, so no tolerance.
            self.assertEqual(abs(a - b).max(), 0.0, array)
        # The user field is there: without the strokes the weights would be 0.
        self.assertGreater(vtk_to_numpy(ours.GetPointData().GetArray("UserWeight")).max(), 0.5)

    def test_shapes_with_a_separatrix(self):
        self.check_same_field("shapes", 150, 3)

    def test_touching_regions(self):
        self.check_same_field("touching", 80, 3)

    def test_bad_strokes_file_is_an_error(self):
        messages = []

        @calldata_type(VTK_STRING)
        def on_error(obj, event, text):
            messages.append(text)

        reader = vtkPNGReader()
        reader.SetFileName(os.path.join(IMAGES, "shapes.png"))
        seg = tfd.tfdStrokeSegmentation()
        seg.SetInputConnection(reader.GetOutputPort())
        with tempfile.TemporaryDirectory() as tmp:
            bad = os.path.join(tmp, "bad.json")
            with open(bad, "w") as f:
                f.write('{"strokes": [{"points": [[60, 80], ["x", 96]]}]}')
            seg.SetStrokesFileName(bad)
            seg.AddObserver(vtkCommand.ErrorEvent, on_error)
            seg.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda obj, event: None)
            seg.Update()
        self.assertEqual(seg.GetStrokeOutput().GetNumberOfCells(), 0)
        self.assertTrue(any("strokes[0].points[1][0]: expected a number" in m for m in messages),
                        messages)


if __name__ == "__main__":
    unittest.main()
