#!/usr/bin/env python3
"""Makes the small reference images in this folder (run it from anywhere; it needs only the
Python standard library). Every image is synthetic: flat shapes with a faint colour texture on a
textured background, so that strokes select the shapes and the colour field has edges to follow.

    python3 Data/Images/make_images.py
"""

import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def write_png(path, width, height, pixel):
    """pixel(x, y) -> (r, g, b), x right and y down; writes an 8-bit RGB PNG."""
    rows = bytearray()
    for y in range(height):
        rows.append(0)  # no filter
        for x in range(width):
            rows.extend(max(0, min(255, int(round(c)))) for c in pixel(x, y))

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
                chunk(b"IDAT", zlib.compress(bytes(rows), 9)) + chunk(b"IEND", b""))


def noise(x, y):
    """Deterministic pixel noise in [-1, 1]."""
    h = (x * 374761393 + y * 668265263) & 0xFFFFFFFF
    h = ((h ^ (h >> 13)) * 1274126177) & 0xFFFFFFFF
    return ((h ^ (h >> 16)) & 0xFFFF) / 32767.5 - 1.0


def shapes(x, y):
    """A red disk with faint rings and a green rectangle with faint stripes on blue waves."""
    if math.hypot(x - 80, y - 96) <= 52:
        r = math.hypot(x - 80, y - 96)
        t = 8 * math.sin(r / 3.0)
        base = (210 + t, 70 + t, 60)
    elif 150 <= x <= 230 and 40 <= y <= 150:
        t = 8 * math.sin(y / 2.5)
        base = (70, 190 + t, 80 + t)
    else:
        t = 14 * math.sin((x + 0.6 * y) / 5.0)
        base = (60 + t, 90 + t, 170 + t)
    return tuple(c + 3 * noise(x, y) for c in base)


def touching(x, y):
    """An orange ellipse and a purple square that share a straight edge, on grey stripes."""
    inside_ellipse = ((x - 70) / 50.0) ** 2 + ((y - 64) / 38.0) ** 2 <= 1.0
    if 100 <= x <= 170 and 24 <= y <= 104:
        t = 6 * math.sin((x - y) / 3.0)
        base = (140 + t, 60, 170 + t)
    elif inside_ellipse:
        t = 6 * math.sin(x / 3.0)
        base = (235, 150 + t, 40)
    else:
        t = 12 * math.sin((y - 0.4 * x) / 4.0)
        base = (120 + t, 120 + t, 120 + t)
    return tuple(c + 3 * noise(x, y) for c in base)


if __name__ == "__main__":
    write_png(os.path.join(HERE, "shapes.png"), 256, 192, shapes)
    write_png(os.path.join(HERE, "touching.png"), 192, 128, touching)
