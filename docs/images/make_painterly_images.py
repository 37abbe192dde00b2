"""Makes the pictures of docs/painterly.md from scikit-image's photographs (never copied into the
tree): each picture is two paintings side by side, scaled down to keep the file small.

usage: /usr/bin/python3 docs/images/make_painterly_images.py [--tfd build/bin/tfd]
Run from the repository root; writes docs/images/painterly-*.png and prints what it ran."""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import skimage
from PIL import Image
from skimage import io, transform


def run(*args):
    print("$", " ".join(args))
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL)


def side_by_side(left, right, scale, out):
    a, b = io.imread(left)[..., :3], io.imread(right)[..., :3]
    gap = np.full((a.shape[0], 6, 3), 255, np.uint8)
    both = np.concatenate([a, gap, b], axis=1)
    small = transform.rescale(both, scale, channel_axis=2, anti_aliasing=True)
    # 256 colours (octree, no dithering): a third of the bytes; the eyes stay green.
    picture = Image.fromarray((small * 255.0 + 0.5).astype(np.uint8))
    picture.quantize(256, Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE).save(out, optimize=True)
    print("wrote", out, os.path.getsize(out) // 1024, "KB")


def nearest_point(tfd, field, x, y):
    """The id of the degenerate point nearest (x, y) in the field's world frame."""
    report = subprocess.run([tfd, "topology", field, "--json"], check=True, capture_output=True,
                            text=True).stdout
    points = json.loads(report)["degenerate_points"]
    best = min(points, key=lambda p: (p["x"] - x) ** 2 + (p["y"] - y) ** 2)
    return best["id"], best["type"], best["x"], best["y"]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--tfd", default="build/bin/tfd")
    args = parser.parse_args()
    tfd = args.tfd
    photos = os.path.join(os.path.dirname(skimage.__file__), "data")
    here = os.path.dirname(os.path.abspath(__file__))
    strokes = os.path.join(here, "..", "..", "Testing", "Photos", "coffee-strokes.json")
    work = tempfile.mkdtemp(prefix="tfd-painterly-")
    w = lambda name: os.path.join(work, name)

    # Paper 2, Fig. 7: coffee.png along its edge field, and along a stroke design of it, whose
    # background takes only the large strokes.
    coffee = os.path.join(photos, "coffee.png")
    run(tfd, "paint", coffee, "--edge-field", "-o", w("coffee-edges.png"))
    run(tfd, "paint", coffee, "--strokes", strokes, "-o", w("coffee-strokes.png"))
    side_by_side(w("coffee-edges.png"), w("coffee-strokes.png"), 0.6,
                 os.path.join(here, "painterly-coffee.png"))

    # Paper 1, Fig. 12: chelsea.png along its edge field, and after a degenerate point of the
    # edge field between the eyes (world frame: y up, 300 rows) is moved to the corner of the left eye.
    chelsea = os.path.join(photos, "chelsea.png")
    run(tfd, "edge-field", chelsea, "-o", w("chelsea.vti"))
    point, kind, x, y = nearest_point(tfd, w("chelsea.vti"), 225.0, 300.0 - 100.0)
    print(f"moving {kind} {point} at ({x:.0f}, {y:.0f}) to (205, {300 - 130})")
    run(tfd, "edit", w("chelsea.vti"), "--move", str(point), "205", str(300 - 130), "-o",
        w("chelsea-moved.vti"))
    run(tfd, "paint", chelsea, "--field", w("chelsea.vti"), "-o", w("chelsea-edges.png"))
    run(tfd, "paint", chelsea, "--field", w("chelsea-moved.vti"), "-o", w("chelsea-moved.png"))
    side_by_side(w("chelsea-edges.png"), w("chelsea-moved.png"), 0.8,
                 os.path.join(here, "painterly-chelsea.png"))

    # The two stroke shapes on astronaut.png's edge field: bent by the curvature (paper 2) and
    # traced along the field (paper 1), the emboss off on the right to show the flat colours.
    astronaut = os.path.join(photos, "astronaut.png")
    run(tfd, "paint", astronaut, "--edge-field", "-o", w("astronaut-bent.png"))
    run(tfd, "paint", astronaut, "--edge-field", "--traced", "--no-emboss", "-o",
        w("astronaut-traced.png"))
    side_by_side(w("astronaut-bent.png"), w("astronaut-traced.png"), 0.6,
                 os.path.join(here, "painterly-astronaut.png"))


if __name__ == "__main__":
    sys.exit(main())
