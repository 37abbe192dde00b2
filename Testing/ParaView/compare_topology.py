"""Utilities/paraview/topology.py prints what `tfd topology --json` prints (label paraview).

    python3 compare_topology.py DESIGN.json DIR [RANKS]

Samples the design with `tfd field`, runs `tfd topology --separatrices --json` on the field, and
runs topology.py on the design with pvpython: the two outputs must be the same text. On RANKS
ranks (mpiexec and pvbatch) the same points in the same order, positions to 1e-9 (a piece's grid
starts at its own first row, so positions may differ in the last bits), and the same count of
separatrices.
"""
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "Utilities", "paraview", "topology.py")


def output(command):
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit("%s failed (%d):\n%s%s" % (" ".join(command), done.returncode, done.stdout, done.stderr))
    return done.stdout


def main(design, directory, ranks=None):
    os.makedirs(directory, exist_ok=True)
    tfd = os.environ["TFD_EXECUTABLE"]
    field = os.path.join(directory, "field.vti")
    output([tfd, "field", design, "-o", field])
    expected = output([tfd, "topology", field, "--separatrices", os.path.join(directory, "s.vtp"), "--json"])
    if ranks:
        got = output([os.environ.get("TFD_MPIEXEC", "mpiexec"), "-n", ranks, "--oversubscribe",
                      os.environ.get("TFD_PVBATCH", "pvbatch"), SCRIPT, design])
    else:
        got = output([os.environ["TFD_PVPYTHON"], SCRIPT, design])
    if ranks:
        a, b = json.loads(expected), json.loads(got)
        same = a["separatrices"] == b["separatrices"] and len(a["degenerate_points"]) == len(b["degenerate_points"])
        for p, q in zip(a["degenerate_points"], b["degenerate_points"]):
            same = same and all(p[k] == q[k] for k in ("id", "type", "index", "element")) and \
                abs(p["x"] - q["x"]) <= 1e-9 and abs(p["y"] - q["y"]) <= 1e-9
        if not same:
            sys.exit("topology.py on %s ranks printed\n%s\ntfd topology --json printed\n%s" % (ranks, got, expected))
        print("topology.py on %s ranks and tfd topology --json agree" % ranks)
        return
    if got != expected:
        sys.exit("topology.py printed\n%s\ntfd topology --json printed\n%s" % (got, expected))
    print("topology.py and tfd topology --json agree: %d lines" % expected.count("\n"))


if __name__ == "__main__":
    main(*sys.argv[1:])
