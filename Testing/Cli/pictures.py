"""tfd's pictures (docs/ibfv.md, docs/command-line.md), checked on the PNGs it writes:

- the GPU and the CPU texture give the same picture in every mode (anisotropy colours, grey,
  minor field, an image beneath): at most 1% of the pixels differ, none by more than 2 levels;
- a stroke picture shows its image (its brightness correlates with the image's away from the
  overlays) and draws each spline in its type's colour;
- a picture of another aspect ratio than the field's has no margins, and a 400-pixel-wide one
  shows its whole title;
- 5,000 degenerate points cover less than a fifth of the picture;
- --animation writes the frames, the last one the picture;
- given a surface field, its CPU picture (tfd render --cpu) is the GPU one within the tolerance
  docs/surfaces.md states, and a picture of another seed is not.

Usage: pictures.py TFD DATA WORKDIR [SURFACE.vtp] (DATA: the repository's Data folder; with a
surface field only its test runs, without it that test is skipped). Needs a display.
"""

import os
import re
import subprocess
import sys
import unittest

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter, vtkXMLPolyDataReader

TFD, DATA, WORK = sys.argv[1:4]
SURFACE = sys.argv[4] if len(sys.argv) > 4 else None
FIG10 = os.path.join(DATA, "Designs", "fig10.json")
SHAPES = os.path.join(DATA, "Images", "shapes.png")
SHAPES_STROKES = os.path.join(DATA, "Images", "shapes.json")
# Spline colours by type (Applications/tfd/Picture.cxx): dual, single, separatrix.
SPLINE_COLOURS = numpy.array([[0, 217, 255], [255, 140, 0], [255, 51, 230]], dtype=float)


def run(*args):
    done = subprocess.run([TFD, *args], capture_output=True, text=True)
    if done.returncode != 0:
        raise AssertionError(f"tfd {' '.join(args)}: {done.stderr}")
    return done.stdout


def read_png(path):
    """RGB as floats, rows from the top (as one looks at the picture)."""
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).astype(float)
    pixels = pixels.reshape(h, w, -1)[::-1]
    if pixels.shape[2] == 1:
        pixels = numpy.repeat(pixels, 3, axis=2)
    return pixels[:, :, :3]


def out(name):
    return os.path.join(WORK, name)


class Agreement(unittest.TestCase):
    """The CPU and GPU textures agree within the tolerance docs/ibfv.md states."""

    def assertAgree(self, gpu, cpu):
        difference = numpy.abs(read_png(gpu) - read_png(cpu)).max(axis=2)
        self.assertLessEqual((difference > 0).mean(), 0.01)
        self.assertLessEqual(difference.max(), 2)

    def test_every_mode(self):
        for mode in ([], ["--minor", "--seed", "7"], ["--grey", "--no-overlays"]):
            with self.subTest(mode=mode):
                run("render", FIG10, "-o", out("gpu.png"), "--size", "320", "240", *mode)
                run("render", FIG10, "-o", out("cpu.png"), "--size", "320", "240", "--cpu", *mode)
                self.assertAgree(out("gpu.png"), out("cpu.png"))

    def test_image_beneath(self):
        for texture, name in (([], "gpu.png"), (["--cpu"], "cpu.png")):
            run("strokes", SHAPES, SHAPES_STROKES, "-o", out("shapes.vti"), "--render", out(name),
                "--width", "256", *texture)
        self.assertAgree(out("gpu.png"), out("cpu.png"))


class StrokePicture(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        run("strokes", SHAPES, SHAPES_STROKES, "-o", out("shapes.vti"), "--splines",
            out("shapes.vtp"), "--render", out("strokes.png"), "--width", "256", "--no-points",
            "--no-separatrices")
        cls.picture = read_png(out("strokes.png"))
        cls.image = read_png(SHAPES)
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(out("shapes.vtp"))
        reader.Update()
        cls.splines = reader.GetOutput()

    def spline_pixels(self):
        """Per spline vertex: its column and row in the picture (rows from the top), its type.
        The field's points are the image's pixels (origin 0, spacing 1, y up); the picture of
        the same width shows them one pixel each."""
        h, w = self.image.shape[:2]
        points = vtk_to_numpy(self.splines.GetPoints().GetData())
        types = vtk_to_numpy(self.splines.GetCellData().GetArray("Type"))
        result = []
        for c in range(self.splines.GetNumberOfCells()):
            ids = self.splines.GetCell(c).GetPointIds()
            for k in range(ids.GetNumberOfIds()):
                x, y = points[ids.GetId(k)][:2]
                i = int(round(x * w / (w - 1) - 0.5))
                j = int(round(h - 1 - (y * h / (h - 1) - 0.5)))
                result.append((i, j, types[c]))
        return result

    def test_shows_the_image_away_from_the_overlays(self):
        h, w = self.image.shape[:2]
        self.assertEqual(self.picture.shape[:2], (h, w))
        away = numpy.ones((h, w), bool)
        for i, j, _ in self.spline_pixels():
            away[max(0, j - 6):j + 7, max(0, i - 6):i + 7] = False
        away[: h // 6] = False  # the title
        away[h // 2:, : w // 2] = False  # the key
        # The strokes (pixel coordinates, y down in the file): a band around each one.
        for (x0, y0), (x1, y1) in (((60, 80), (100, 112)), ((170, 70), (210, 120))):
            away[min(y0, y1) - 8:max(y0, y1) + 8, min(x0, x1) - 8:max(x0, x1) + 8] = False
        self.assertGreater(away.mean(), 0.3)
        # Red, green and blue together: the shapes differ in hue more than in brightness.
        correlation = numpy.corrcoef(self.picture[away].ravel(), self.image[away].ravel())[0, 1]
        self.assertGreater(correlation, 0.8)

    def test_splines_in_their_type_colours(self):
        samples = self.spline_pixels()
        types = {t for _, _, t in samples}
        self.assertTrue(types)
        for t in types:
            at = [(i, j) for i, j, s in samples if s == t]
            near = 0
            for i, j in at:
                patch = self.picture[max(0, j - 1):j + 2, max(0, i - 1):i + 2].reshape(-1, 3)
                near += numpy.linalg.norm(patch - SPLINE_COLOURS[t], axis=1).min() < 40
            with self.subTest(type=t):
                self.assertGreaterEqual(near / len(at), 0.8)


class Layout(unittest.TestCase):
    def test_no_margins_at_another_aspect_ratio(self):
        # fig10's field is 4:3; a 3:1 picture shows its middle, texture to every edge.
        run("render", FIG10, "-o", out("wide.png"), "--size", "450", "150", "--no-overlays")
        picture = read_png(out("wide.png"))
        for border in (picture[0], picture[-1], picture[:, 0], picture[:, -1]):
            self.assertLess((border.min(axis=1) >= 250).mean(), 0.1)

    def test_whole_title_at_400_pixels(self):
        # A flat texture (low contrast, grey) so that the title's light box stands out.
        text = run("render", FIG10, "-o", out("title.png"), "--size", "400", "300", "--grey",
                   "--contrast", "0.1", "--no-points", "--no-separatrices")
        self.assertNotIn("title cut", text)
        picture = read_png(out("title.png")).mean(axis=2)
        box = picture[:60] >= 215  # the title box: 80% white over mid-grey
        columns = numpy.nonzero(box.any(axis=0))[0]
        self.assertGreater(columns.max() - columns.min(), 200)  # the title is there
        self.assertLess(columns.max(), 396)  # and ends inside the picture
        # It took more than one line: rows of box above and below a gap of text.
        rows = numpy.nonzero(box.sum(axis=1) > 100)[0]
        self.assertGreater(rows.max() - rows.min(), 25)


class ManyPoints(unittest.TestCase):
    def test_five_thousand_points_cover_under_a_fifth(self):
        # Smoothed noise tensors (a Gaussian of one cell): a degenerate point in about twenty
        # cells.
        rng = numpy.random.default_rng(5)
        nx, ny = 400, 300
        fx, fy = numpy.fft.fftfreq(nx)[None, :], numpy.fft.fftfreq(ny)[:, None]
        kernel = numpy.exp(-2 * numpy.pi ** 2 * (fx ** 2 + fy ** 2))
        u, v = (numpy.real(numpy.fft.ifft2(numpy.fft.fft2(rng.standard_normal((ny, nx))) * kernel)).ravel()
                for _ in range(2))
        field = vtkImageData()
        field.SetDimensions(nx, ny, 1)
        field.SetSpacing(1.0 / (nx - 1), 1.0 / (nx - 1), 1.0)
        tensors = numpy.zeros((nx * ny, 9))
        tensors[:, 0], tensors[:, 4], tensors[:, 1], tensors[:, 3] = u, -u, v, v
        array = numpy_to_vtk(tensors, deep=True)
        array.SetName("Tensors")
        field.GetPointData().SetTensors(array)
        writer = vtkXMLImageDataWriter()
        writer.SetInputData(field)
        writer.SetFileName(out("noise.vti"))
        writer.Write()
        text = run("render", out("noise.vti"), "-o", out("points.png"), "--no-separatrices",
                   "--cpu", "--size", "600", "450")
        count = int(re.search(r"degenerate  (\d+)", text).group(1))
        self.assertGreaterEqual(count, 5000)
        self.assertRegex(text, r"picture     \d+ points as \d+-pixel dots")
        run("render", out("noise.vti"), "-o", out("no_points.png"), "--no-separatrices",
            "--no-points", "--cpu", "--size", "600", "450")
        covered = numpy.abs(read_png(out("points.png")) - read_png(out("no_points.png"))).max(axis=2)
        self.assertLess((covered > 0).mean(), 0.2)


class Animation(unittest.TestCase):
    def test_frames(self):
        folder = out("frames")
        run("render", FIG10, "-o", out("last.png"), "--size", "200", "150", "--animation",
            folder, "--frames", "3")
        frames = [read_png(os.path.join(folder, f"frame-{k:04d}.png")) for k in range(4)]
        self.assertFalse(os.path.exists(os.path.join(folder, "frame-0004.png")))
        for a, b in zip(frames, frames[1:]):
            self.assertGreater(numpy.abs(a - b).mean(), 1.0)  # the texture moves
        self.assertEqual(numpy.abs(frames[-1] - read_png(out("last.png"))).max(), 0)


@unittest.skipUnless(SURFACE, "no surface field given")
class SurfaceAgreement(unittest.TestCase):
    """On a surface: on its pixels (not the white background), 97% within 8 levels of the GPU
    picture and a mean difference below 2 levels."""

    def differences(self, mode, cpu_mode):
        text = run("render", SURFACE, "-o", out("surface_gpu.png"), "--size", "320", "240", *mode)
        self.assertIn("texture     GPU, screen space", text)
        text = run("render", SURFACE, "-o", out("surface_cpu.png"), "--size", "320", "240",
                   "--cpu", *mode, *cpu_mode)
        self.assertIn("texture     CPU, screen space", text)
        gpu, cpu = read_png(out("surface_gpu.png")), read_png(out("surface_cpu.png"))
        on = (gpu.min(axis=2) < 250) | (cpu.min(axis=2) < 250)
        self.assertGreater(on.mean(), 0.2)
        return numpy.abs(gpu - cpu).max(axis=2)[on]

    def test_cpu_is_the_gpu_picture(self):
        for mode in ([], ["--no-overlays", "--minor", "--view", "40", "-20", "--frames", "3"]):
            with self.subTest(mode=mode):
                difference = self.differences(mode, [])
                self.assertGreaterEqual((difference <= 8).mean(), 0.97)
                self.assertLess(difference.mean(), 2.0)

    def test_another_seed_is_another_picture(self):
        self.assertGreater(self.differences(["--no-overlays"], ["--seed", "7"]).mean(), 10.0)


if __name__ == "__main__":
    os.makedirs(WORK, exist_ok=True)
    unittest.main(argv=sys.argv[:1] + (["SurfaceAgreement"] if SURFACE else []), verbosity=2)
