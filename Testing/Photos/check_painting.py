"""A painting of a photograph follows its field and keeps its colours: scikit-image's
chelsea.png painted by tfd paint along its edge field (defaults) has, in every 32 x 32 block, a
mean colour within 8% of the photograph's, and where the field is strongly anisotropic and the
painting's own structure tensor coherent, the painting's streaks (the structure tensor's minor
eigenvector, computed here with SciPy) lie within 20 degrees of the field's major eigenvector on
at least 70% of those pixels (and across it on under 10%). Painting it again with the same seed gives the same file.

usage: check_painting.py --tfd TFD --work DIR
Exit 125 (a skipped test) where scikit-image's photographs are not installed."""
import argparse
import math
import os
import subprocess
import sys

import numpy as np

from check_photo_fields import field_direction, photograph


def streaks(painting, scale):
    """The painting's streak direction (radians, x right, y down) and coherence."""
    from scipy import ndimage
    grey = painting[..., :3].astype(np.float64).mean(axis=2)
    gx = ndimage.gaussian_filter(grey, 1.0, order=(0, 1))
    gy = ndimage.gaussian_filter(grey, 1.0, order=(1, 0))
    j = [ndimage.gaussian_filter(v, scale) for v in (gx * gx, gx * gy, gy * gy)]
    gap = np.hypot(j[0] - j[2], 2.0 * j[1])
    coherence = gap / np.maximum(j[0] + j[2], 1e-300)
    return 0.5 * np.arctan2(2.0 * j[1], j[0] - j[2]) + math.pi / 2.0, coherence


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--tfd", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    image = photograph("chelsea.png")
    if image is None:
        print("scikit-image's photographs are not installed (python3-skimage): skipped")
        return 125
    from skimage import io
    os.makedirs(args.work, exist_ok=True)
    field = os.path.join(args.work, "chelsea.vti")
    paintings = [os.path.join(args.work, name) for name in ("painting.png", "again.png")]
    subprocess.run([args.tfd, "edge-field", image, "-o", field], check=True,
                   stdout=subprocess.DEVNULL)
    for painting in paintings:
        subprocess.run([args.tfd, "paint", image, "--field", field, "-o", painting], check=True,
                       stdout=subprocess.DEVNULL)
    same = open(paintings[0], "rb").read() == open(paintings[1], "rb").read()
    photo = io.imread(image)[..., :3].astype(np.float64)
    painted = io.imread(paintings[0])[..., :3].astype(np.float64)
    height, width = photo.shape[:2]
    worst = 0.0
    for y in range(0, height - 31, 32):
        for x in range(0, width - 31, 32):
            block = np.abs(painted[y:y + 32, x:x + 32].mean(axis=(0, 1)) -
                           photo[y:y + 32, x:x + 32].mean(axis=(0, 1)))
            worst = max(worst, float(block.max()) / 255.0)
    major = field_direction(field, height)
    direction, coherence = streaks(painted, 4.0)
    difference = np.abs((major - direction + math.pi / 2.0) % math.pi - math.pi / 2.0)
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(field)
    reader.Update()
    anisotropy = vtk_to_numpy(reader.GetOutput().GetPointData().GetArray("Anisotropy"))
    anisotropy = anisotropy.reshape(height, width)[::-1, :]
    chosen = (coherence > 0.5) & (anisotropy > 0.5 * anisotropy.max())
    share = float(np.mean(difference[chosen] < math.radians(20.0)))
    # The same measure against the field turned by 90 degrees must fail: it measures something.
    across = float(np.mean(difference[chosen] > math.radians(70.0)))
    print("worst block colour %.1f%% (at most 8%%); streaks within 20 degrees of the field on "
          "%.1f%% of %d pixels (at least 70%%), across it on %.1f%% (under 10%%); same seed, same "
          "file: %s" % (100.0 * worst, 100.0 * share, int(chosen.sum()), 100.0 * across, same))
    failed = (worst > 0.08 or share < 0.7 or across > 0.1 or chosen.sum() < 0.1 * width * height
              or not same)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
