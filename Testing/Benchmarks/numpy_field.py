"""The numpy peer of the field-evaluation benchmark: the same basis sum, written the way a
Python user would, one whole-grid array expression per element. Reads the compiled terms that
the benchmark writes, prints "<best seconds per evaluation> <checksum>"."""

import sys
import time

import numpy as np


def evaluate(n, x0, dx, terms):
    axis = x0 + dx * np.arange(n)
    X, Y = np.meshgrid(axis, axis)  # rows are y, x fastest, as the grid is stored
    U = np.zeros_like(X)
    V = np.zeros_like(X)
    for cx, cy, decay, order, pr, pi, qr, qi in terms:
        zx = X - cx
        zy = Y - cy
        g = np.exp(-decay * (zx * zx + zy * zy))
        if order == 0:
            re, im = 1.0, 0.0
        elif order == 1:
            re, im = zx, zy
        else:
            re, im = zx * zx - zy * zy, 2.0 * zx * zy
        U += g * (pr * re + qr * im)
        V += g * (pi * re + qi * im)
    return U, V


def main(path):
    with open(path) as f:
        n, x0, dx = f.readline().split()
        terms = [[float(v) for v in line.split()] for line in f if line.strip()]
    n, x0, dx = int(n), float(x0), float(dx)
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        U, V = evaluate(n, x0, dx, terms)
        best = min(best, time.perf_counter() - start)
    print(best, float(U.sum() + 0.5 * V.sum()))


if __name__ == "__main__":
    main(sys.argv[1])
