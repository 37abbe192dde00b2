"""How tfd encodes field files (docs/arrays.md), checked on the files it writes:

- by default the arrays are appended raw binary, uncompressed, and the derived arrays
  (eigenvectors, anisotropy) single precision; --compress gives zlib, --double-derived double;
- every encoding holds the same tensors, bit for bit, as a zlib and base64 file the earlier
  tfd wrote (Testing/Data/Fields), and single-precision derived arrays are the doubles rounded;
- tfd topology, edit and render read every one of them, old or new, alike; edit and strokes
  compress on request too.

Usage: field_files.py TFD DESIGN.json OLD.vti WORKDIR (the old file sampled from DESIGN.json on
a 16 x 12 grid).
"""

import json
import os
import re
import subprocess
import sys
import unittest

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_DOUBLE, VTK_FLOAT
from vtkmodules.vtkIOXML import vtkXMLImageDataReader

TFD, DESIGN, OLD, WORK = sys.argv[1:5]
DERIVED = ("MajorEigenvector", "MinorEigenvector", "Anisotropy")


def run(*args):
    """tfd's stdout; fails the test with its stderr if it exits non-zero."""
    done = subprocess.run([TFD, *args], capture_output=True, text=True, env=dict(
        os.environ, DISPLAY=""))
    if done.returncode != 0:
        raise AssertionError(f"tfd {' '.join(args)}: exit {done.returncode}: {done.stderr}")
    return done.stdout


def header(path):
    """The VTKFile element's attributes and the AppendedData encoding."""
    with open(path, "rb") as f:
        text = f.read(4096).decode("latin-1")
    element = re.search(r"<VTKFile([^>]*)>", text).group(1)
    attributes = dict(re.findall(r'(\w+)="([^"]*)"', element))
    attributes["encoding"] = re.search(r'<AppendedData encoding="(\w+)"', text).group(1)
    return attributes


def point_arrays(path):
    reader = vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    pd = reader.GetOutput().GetPointData()
    return {pd.GetArrayName(k): pd.GetArray(k) for k in range(pd.GetNumberOfArrays())}


def field(name, *options):
    path = os.path.join(WORK, name)
    run("field", DESIGN, "-o", path, "--resolution", "16", "12", *options)
    return path


class FieldFiles(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        os.makedirs(WORK, exist_ok=True)
        cls.plain = field("plain.vti")
        cls.zlib = field("zlib.vti", "--compress")
        cls.double = field("double.vti", "--compress", "--double-derived")

    def test_default_is_raw_and_uncompressed(self):
        h = header(self.plain)
        self.assertNotIn("compressor", h)
        self.assertEqual(h["encoding"], "raw")
        self.assertEqual(h["header_type"], "UInt64")

    def test_compress_gives_zlib(self):
        for path in (self.zlib, self.double):
            self.assertEqual(header(path)["compressor"], "vtkZLibDataCompressor")
            self.assertEqual(header(path)["encoding"], "raw")

    def test_the_old_file_is_zlib_and_base64(self):
        # What the test below reads is really the earlier format.
        h = header(OLD)
        self.assertEqual((h["compressor"], h["encoding"]), ("vtkZLibDataCompressor", "base64"))

    def test_every_encoding_holds_the_same_tensors_bit_for_bit(self):
        old = vtk_to_numpy(point_arrays(OLD)["Tensors"]).view(numpy.uint64)
        self.assertEqual(old.shape, (16 * 12, 9))
        for path in (self.plain, self.zlib, self.double):
            tensors = point_arrays(path)["Tensors"]
            self.assertEqual(tensors.GetDataType(), VTK_DOUBLE, path)
            numpy.testing.assert_array_equal(vtk_to_numpy(tensors).view(numpy.uint64), old)

    def test_derived_arrays_are_single_precision_unless_asked(self):
        old = point_arrays(OLD)
        for path, kind in ((self.plain, VTK_FLOAT), (self.zlib, VTK_FLOAT),
                           (self.double, VTK_DOUBLE)):
            arrays = point_arrays(path)
            for name in DERIVED:
                self.assertEqual(arrays[name].GetDataType(), kind, f"{path}: {name}")
                expected = vtk_to_numpy(old[name])
                if kind == VTK_FLOAT:
                    expected = expected.astype(numpy.float32)
                numpy.testing.assert_array_equal(vtk_to_numpy(arrays[name]), expected)

    def test_readers_take_old_and_new_files_alike(self):
        def topology(path):
            return json.loads(run("topology", path, "--json"))

        def points(result):
            # The old file was written before fields carried their design's elements, so its
            # points are all "element": -1; everything else must agree.
            return [{k: v for k, v in p.items() if k != "element"}
                    for p in result["degenerate_points"]]

        expected = topology(OLD)
        self.assertTrue(expected["degenerate_points"])
        new = topology(self.plain)
        self.assertEqual(points(new), points(expected))
        self.assertEqual(new["separatrices"], expected["separatrices"])
        for path in (self.zlib, self.double):
            self.assertEqual(topology(path), new, path)
        for k, path in enumerate((OLD, self.plain)):
            rotated = os.path.join(WORK, f"rotated{k}.vti")
            run("edit", path, "--rotate", "90", "-o", rotated)
            self.assertNotIn("compressor", header(rotated))
            picture = os.path.join(WORK, f"render{k}.png")
            run("render", path, "-o", picture, "--cpu", "--no-overlays", "--size", "64", "64")
            self.assertGreater(os.path.getsize(picture), 0)

    def test_edit_and_strokes_compress_when_asked(self):
        out = os.path.join(WORK, "edited_zlib.vti")
        run("edit", OLD, "--rotate", "90", "-o", out, "--compress")
        self.assertEqual(header(out)["compressor"], "vtkZLibDataCompressor")
        images = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data",
                              "Images")
        for options, compressor in (((), None), (("--compress",), "vtkZLibDataCompressor")):
            out = os.path.join(WORK, "strokes.vti")
            regions = os.path.join(WORK, "regions.vti")
            run("strokes", os.path.join(images, "shapes.png"), os.path.join(images, "shapes.json"),
                "-o", out, "--regions", regions, *options)
            for path in (out, regions):
                self.assertEqual(header(path).get("compressor"), compressor, path)
            self.assertEqual(point_arrays(out)["Anisotropy"].GetDataType(), VTK_FLOAT)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
