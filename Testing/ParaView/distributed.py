"""Distributed runs of the plugin against the serial one (label paraview; docs/paraview.md).

    python3 distributed.py serial DIR          write the designs and the one-process results
    python3 distributed.py ranks N DIR         run on N ranks and compare with them

The designs: random elements on a 2048 x 2048 grid, and elements placed exactly on the rows
where 2, 3 and 4 pieces meet (the design field is split in slabs of rows), so that points lie on
piece boundaries (1024 x 1024); their points must be the same set (count, index, type, position to 1e-9), none
twice. The separatrices, for which every rank holds the whole field, on a 512 x 512 random
design: the same lines within 1e-6 of the domain size.
"""
import json
import os
import random
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
N = 2048
BOUNDS = [-4.0, 4.0, -4.0, 4.0]


def designs():
    """(name, design, with separatrices)"""
    rng = random.Random(20)
    kinds = ["wedge", "trisector", "node", "center", "saddle"]
    scattered = [{"type": rng.choice(kinds), "center": [rng.uniform(-3.5, 3.5), rng.uniform(-3.5, 3.5)],
                  "rotation": rng.uniform(0, 3.14)} for _ in range(14)]
    # Grid rows where pieces meet: the extent translator's slab boundaries for 2, 3 and 4 pieces.
    spacing = (BOUNDS[3] - BOUNDS[2]) / (1024 - 1)
    rows = sorted({p * (1024 - 1) // n for n in (2, 3, 4) for p in range(1, n)})
    on_boundary = [{"type": kinds[k % 4], "center": [-3.0 + 1.1 * k, BOUNDS[2] + r * spacing]}
                   for k, r in enumerate(rows)]
    on_boundary.append({"type": "regular", "center": [0.0, 0.0], "direction": [1.0, 0.2]})
    for name, elements, n, lines in (("random", scattered, N, False), ("boundary", on_boundary, 1024, False),
                                     ("lines", scattered, 512, True)):
        yield name, {"format": "tfd-design", "version": 1, "name": name,
                     "domain": {"bounds": BOUNDS, "resolution": [n, n]}, "decay": 0.6,
                     "elements": elements}, lines


def run(ranks, design, out, lines):
    pvbatch = [os.environ.get("TFD_PVBATCH", "pvbatch"), os.path.join(HERE, "pieces.py"), design, out]
    if lines:
        pvbatch.append("--separatrices")
    command = pvbatch if ranks == 0 else [os.environ.get("TFD_MPIEXEC", "mpiexec"), "-n", str(ranks),
                                          "--oversubscribe"] + pvbatch
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0 or not os.path.exists(out):
        sys.exit("%s failed (%d):\n%s%s" % (" ".join(command), done.returncode, done.stdout, done.stderr))
    if "ERR" in done.stderr:
        sys.exit("%s reported errors:\n%s" % (" ".join(command), done.stderr))
    with open(out) as f:
        return json.load(f)


def compare(name, serial, got, ranks):
    size = BOUNDS[1] - BOUNDS[0]
    if got["ranks"] != ranks:
        sys.exit("%s: ran on %d ranks, not %d" % (name, got["ranks"], ranks))
    a, b = sorted(serial["points"]), sorted(got["points"])
    if len(a) != len(b):
        sys.exit("%s on %d ranks: %d degenerate points, serial %d" % (name, ranks, len(b), len(a)))
    for p, q in zip(a, b):
        if p[0] != q[0] or p[1] != q[1] or abs(p[2] - q[2]) > 1e-9 or abs(p[3] - q[3]) > 1e-9:
            sys.exit("%s on %d ranks: point %s, serial %s" % (name, ranks, q, p))
    la, lb = serial["separatrices"], list(got["separatrices"])
    if len(la) != len(lb):
        sys.exit("%s on %d ranks: %d separatrices, serial %d" % (name, ranks, len(lb), len(la)))

    def distance(s, t):
        if s["family"] != t["family"] or len(s["xy"]) != len(t["xy"]):
            return float("inf")
        return max(max(abs(p[0] - q[0]), abs(p[1] - q[1])) for p, q in zip(s["xy"], t["xy"]))

    for s in la:  # each serial line has its own twin among the distributed ones
        best = min(range(len(lb)), key=lambda k: distance(s, lb[k]))
        if distance(s, lb[best]) > 1e-6 * size:
            sys.exit("%s on %d ranks: the separatrix from %s (%d points) has no twin"
                     % (name, ranks, s["xy"][0], len(s["xy"])))
        lb.pop(best)
    print("%s on %d ranks: %d points, %d separatrices, as the serial run"
          % (name, ranks, len(b), len(lb)))


def main(mode, arg, directory=None):
    if mode == "serial":
        os.makedirs(arg, exist_ok=True)
        for name, design, lines in designs():
            path = os.path.join(arg, name + ".json")
            with open(path, "w") as f:
                json.dump(design, f)
            result = run(0, path, os.path.join(arg, name + "-serial.json"), lines)
            if result["ranks"] != 1 or not result["points"] or (lines and not result["separatrices"]):
                sys.exit("%s: the serial run found nothing" % name)
            print("%s: %d points, %d separatrices" % (name, len(result["points"]), len(result["separatrices"])))
        return
    ranks = int(arg)
    for name, _, lines in designs():
        with open(os.path.join(directory, name + "-serial.json")) as f:
            serial = json.load(f)
        got = run(ranks, os.path.join(directory, name + ".json"),
                  os.path.join(directory, "%s-%d.json" % (name, ranks)), lines)
        compare(name, serial, got, ranks)


if __name__ == "__main__":
    main(*sys.argv[1:])
