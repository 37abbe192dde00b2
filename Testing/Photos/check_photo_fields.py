"""Fields from photographs follow the photograph: the stroke design of coffee.png and the image
edge field of chelsea.png (scikit-image's photographs) with tfd's defaults have at most one
degenerate point per 2,500 pixels, and where a structure tensor at 2% of the image's size is
coherent, the field's major direction is within 20 degrees of that structure's on at least 75%
of the pixels. The reference structure tensor is computed here with SciPy, independently of the
OpenCV filters tfd uses.

usage: check_photo_fields.py --tfd TFD --work DIR (strokes STROKES.json | edge)
Exit 125 (a skipped test) where scikit-image's photographs are not installed."""
import argparse
import json
import math
import os
import subprocess
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def photograph(name):
    try:
        import skimage
    except ImportError:
        return None
    path = os.path.join(os.path.dirname(skimage.__file__), "data", name)
    return path if os.path.exists(path) else None


def reference(path):
    """Edge direction (radians, image frame: x right, y down) and coherence of the structure
    tensor of the colour channels: Gaussian derivatives of sigma 1, averaged at 2% of the larger
    side."""
    from scipy import ndimage
    from skimage import io
    image = io.imread(path).astype(np.float64)
    if image.ndim == 2:
        image = image[..., None]
    image = image[..., :3]
    scale = 0.02 * max(image.shape[0], image.shape[1])
    j = np.zeros(image.shape[:2] + (3,))
    for c in range(image.shape[2]):
        gx = ndimage.gaussian_filter(image[..., c], 1.0, order=(0, 1))
        gy = ndimage.gaussian_filter(image[..., c], 1.0, order=(1, 0))
        j[..., 0] += gx * gx
        j[..., 1] += gx * gy
        j[..., 2] += gy * gy
    for k in range(3):
        j[..., k] = ndimage.gaussian_filter(j[..., k], scale)
    gap = np.hypot(j[..., 0] - j[..., 2], 2.0 * j[..., 1])
    coherence = gap / np.maximum(j[..., 0] + j[..., 2], 1e-300)
    gradient = 0.5 * np.arctan2(2.0 * j[..., 1], j[..., 0] - j[..., 2])
    return gradient + math.pi / 2.0, coherence


def field_direction(path, height):
    """The field's major direction per pixel in the image frame (VTK row j is image row
    height - 1 - j, y up)."""
    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    t = vtk_to_numpy(reader.GetOutput().GetPointData().GetArray("Tensors")).reshape(height, -1, 9)
    major = 0.5 * np.arctan2(2.0 * t[..., 1], t[..., 0] - t[..., 4])
    return -major[::-1, :]


def degenerate_points(tfd, field):
    out = subprocess.run([tfd, "topology", field, "--json"], check=True, capture_output=True,
                         text=True).stdout
    return len(json.loads(out)["degenerate_points"])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--tfd", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("kind", choices=["strokes", "edge"])
    parser.add_argument("strokes", nargs="?")
    args = parser.parse_args()
    image = photograph("coffee.png" if args.kind == "strokes" else "chelsea.png")
    if image is None:
        print("scikit-image's photographs are not installed (python3-skimage): skipped")
        return 125
    os.makedirs(args.work, exist_ok=True)
    field = os.path.join(args.work, args.kind + ".vti")
    if args.kind == "strokes":
        command = [args.tfd, "strokes", image, args.strokes, "-o", field]
    else:
        command = [args.tfd, "edge-field", image, "-o", field]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    edge, coherence = reference(image)
    height, width = coherence.shape
    points = degenerate_points(args.tfd, field)
    limit = width * height // 2500
    print("%s: %d degenerate points (at most %d)" % (os.path.basename(image), points, limit))
    major = field_direction(field, height)
    difference = np.abs((major - edge + math.pi / 2.0) % math.pi - math.pi / 2.0)
    coherent = coherence > 0.5
    share = float(np.mean(difference[coherent] < math.radians(20.0)))
    print("coherent on %.0f%% of the pixels; within 20 degrees there on %.1f%%"
          % (100.0 * coherent.mean(), 100.0 * share))
    failed = points > limit or share < 0.75 or coherent.mean() < 0.3
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
