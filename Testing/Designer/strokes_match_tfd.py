"""A strokes journal replayed by tfd-designer saves the strokes file it builds and the combined
field; the strokes file must hold the same strokes and changes as the expected one, and the field
must be, byte for byte, the field `tfd strokes` writes of both files with the same Tau and Gamma.

    python3 strokes_match_tfd.py --designer BIN --tfd BIN --journal J --image PNG
        --strokes EXPECTED.json --tau T --gamma G --work DIR
"""

import argparse
import json
import os
import subprocess
import sys


def run(*command):
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{' '.join(command)}: exit {done.returncode}\n{done.stdout}{done.stderr}")


def main():
    parser = argparse.ArgumentParser()
    for option in ("--designer", "--tfd", "--journal", "--image", "--strokes", "--tau", "--gamma",
                   "--work"):
        parser.add_argument(option, required=True)
    a = parser.parse_args()
    os.makedirs(a.work, exist_ok=True)
    saved = os.path.join(a.work, "strokes.json")
    field = os.path.join(a.work, "field.vti")
    for out in (saved, field):
        if os.path.exists(out):
            os.remove(out)
        run(a.designer, "--session-dir", os.path.join(a.work, "sessions"), "--replay", a.journal,
            "--save", out, "--quit")
    with open(saved) as f, open(a.strokes) as g:
        got, expected = json.load(f), json.load(g)
    if got != expected:
        sys.exit(f"{saved} holds\n{json.dumps(got)}\nexpected {a.strokes}:\n{json.dumps(expected)}")
    with open(field, "rb") as f:
        ours = f.read()
    for strokes in (saved, a.strokes):
        reference = os.path.join(a.work, "tfd-" + os.path.basename(strokes).replace(".json", ".vti"))
        run(a.tfd, "strokes", a.image, strokes, "-o", reference, "--tau", a.tau, "--gamma", a.gamma)
        with open(reference, "rb") as f:
            if f.read() != ours:
                sys.exit(f"{field} differs from {reference} (tfd strokes of {strokes})")
    print(f"{saved} is {a.strokes}; {field} is tfd strokes' field of both, byte for byte")


if __name__ == "__main__":
    main()
