"""The session journal applied without tfd-designer: each action done with tfd's Python package
(tfdDesign's setters, or its design-file document where it has none) and the result written by
tfdDesign.WriteFile (a surface design's mesh named relative to the file written, as
tfd-designer saves it). `compare` runs `tfd-designer --replay J --save OUT --quit` beside it and
checks that the two files are the same, byte for byte. With --baseline, the first journal's
run also writes --screenshot, which must match that image (vtkTesting's comparison, as the
rendering tests do, both shrunk by 4 so the baseline stays small).

    python3 replay_with_tfd.py compare --designer BIN JOURNAL... --work DIR [--expect DESIGN]
        [--baseline PNG]
    python3 replay_with_tfd.py baseline SCREENSHOT BASELINE   # a new baseline from a screenshot
"""

import argparse
import json
import os
import subprocess
import sys

import tfd


class Failed(Exception):
    pass


def checked(design, call, *args):
    result = call(*args)
    if design.GetLastError():
        raise Failed(design.GetLastError())
    return result


def document(design):
    return json.loads(design.WriteString())


def replace(design, doc):
    if not design.ReadString(json.dumps(doc)):
        raise Failed(design.GetLastError())


def new_design():
    d = tfd.tfdDesign()
    replace(d, {"format": "tfd-design", "version": 1, "combine": "exact", "elements": []})
    return d


# tfdDesign's setter of each element key, and whether it takes the value's components.
SETTERS = {
    "center": ("SetElementCenter", True),
    "rotation": ("SetElementRotation", False),
    "scale": ("SetElementScale", False),
    "twist": ("SetElementTwist", False),
    "direction": ("SetElementDirection", True),
    "magnitude": ("SetElementMagnitude", False),
    "order": ("SetElementOrder", False),
}


def set_key(design, i, key, value):
    if key in SETTERS:
        name, spread = SETTERS[key]
        checked(design, getattr(design, name), i, *(value if spread else [value]))
    elif key == "decay":
        if value is None:
            checked(design, design.UseDesignDecay, i)
        else:
            checked(design, design.SetElementDecay, i, value)
    elif key == "matrix":
        checked(design, design.SetElementMatrix, i, *value[0], *value[1])
    elif key == "type":
        # No setter: keep what every type has (and the twist between singular types).
        doc = document(design)
        old = doc["elements"][i]
        new = {k: old[k] for k in ("center", "rotation", "scale", "decay") if k in old}
        new["type"] = value
        if "twist" in old and old["type"] != "regular" and value != "regular":
            new["twist"] = old["twist"]
        doc["elements"][i] = new
        replace(design, doc)
    else:
        raise Failed("unknown element key " + key)


def apply(design, action):
    """The design after one action (undo and redo are the caller's)."""
    kind = action["action"]
    if kind == "new":
        return new_design()
    if kind == "open" and "mesh" in action:
        # A surface design names its mesh by an absolute path until it is written (write()).
        d = tfd.tfdDesign()
        replace(d, {"format": "tfd-design", "version": 1,
                    "domain": {"surface": os.path.abspath(action["mesh"])}, "elements": []})
        return d
    if kind == "open":
        d = tfd.tfdDesign()
        if not d.ReadFile(action["design"]):
            raise Failed(d.GetLastError())
        doc = document(d)
        if "surface" in doc["domain"]:
            doc["domain"]["surface"] = os.path.normpath(os.path.join(
                os.path.dirname(os.path.abspath(action["design"])), doc["domain"]["surface"]))
            replace(d, doc)
        return d
    d = tfd.tfdDesign()
    replace(d, document(design))
    surface = "surface" in document(d)["domain"]
    points = kind in ("add", "move") or (
        kind == "set" and action["key"] in ("center", "direction", "reference"))
    if surface and points:
        # tfdDesign's element setters are planar: [x, y, z] points go into the document.
        doc = document(d)
        if kind == "add":
            doc["elements"].append(action["element"])
        else:
            key = "center" if kind == "move" else action["key"]
            doc["elements"][action["element"]][key] = action["to" if kind == "move" else "value"]
        replace(d, doc)
    elif kind == "add":
        e = action["element"]
        i = checked(d, d.AddElement, e["type"], *e.get("center", [0.0, 0.0]))
        for key, value in e.items():
            if key not in ("type", "center"):
                set_key(d, i, key, value)
    elif kind == "move":
        checked(d, d.SetElementCenter, action["element"], *action["to"])
    elif kind == "rotate":
        i = action["element"]
        checked(d, d.SetElementRotation, i, d.GetElementRotation(i) + action["angle"])
    elif kind == "set":
        set_key(d, action["element"], action["key"], action["value"])
    elif kind == "remove":
        checked(d, d.RemoveElement, action["element"])
    elif kind == "set-design":
        key, value = action["key"], action["value"]
        if key == "decay":
            checked(d, d.SetDecay, value)
        elif key == "combine":
            checked(d, d.SetCombine, value)
        elif key == "domain":
            checked(d, d.SetBounds, *value.get("bounds", [-1.0, 1.0, -1.0, 1.0]))
            checked(d, d.SetResolution, *value.get("resolution", [256, 256]))
        else:  # name: no setter
            doc = document(d)
            doc[key] = value
            replace(d, doc)
    elif kind in ("cancel", "move-point"):
        doc = document(d)
        if kind == "cancel":
            edit = {"type": "cancel", "points": action["points"]}
        else:
            edit = {"type": "move", "point": action["point"], "target": action["to"]}
        if "radius" in action:
            edit["radius"] = action["radius"]
        doc["edits"].append(edit)
        replace(d, doc)
    elif kind == "edit":
        doc = document(d)
        doc["edits"].append(action["edit"])
        replace(d, doc)
    else:
        raise Failed("unknown action " + kind)
    return d


def write(design, path):
    """design to path as tfd-designer saves it: a surface design's mesh relative to the file."""
    doc = document(design)
    if "surface" in doc["domain"]:
        doc["domain"]["surface"] = os.path.relpath(
            doc["domain"]["surface"], os.path.dirname(os.path.abspath(path)))
        design = tfd.tfdDesign()
        replace(design, doc)
    if not design.WriteFile(path):
        raise Failed(design.GetLastError())


def replay(actions):
    history = [new_design()]
    at = 0
    for k, action in enumerate(actions):
        kind = action["action"]
        if kind == "undo":
            at -= 1
        elif kind == "redo":
            at += 1
        else:
            history[at + 1:] = [apply(history[at], action)]
            at += 1
        if not 0 <= at < len(history):
            raise Failed("actions[%d]: nothing to %s" % (k, kind))
    return history[at]


def shrunk(png):
    """The PNG's colours (no alpha) averaged over 4 x 4 pixels."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.vtkImagingCore import vtkImageExtractComponents, vtkImageShrink3D
    reader = vtkPNGReader()
    reader.SetFileName(png)
    shrink = vtkImageShrink3D()
    shrink.SetInputConnection(reader.GetOutputPort())
    shrink.SetShrinkFactors(4, 4, 1)
    shrink.AveragingOn()
    rgb = vtkImageExtractComponents()
    rgb.SetInputConnection(shrink.GetOutputPort())
    rgb.SetComponents(0, 1, 2)
    rgb.Update()
    rgb.sources = (reader, shrink)  # the pipeline lives as long as its end
    return rgb


def write_baseline(png, baseline):
    """Makes baseline of a screenshot (`python3 replay_with_tfd.py baseline SHOT BASELINE`)."""
    from vtkmodules.vtkIOImage import vtkPNGWriter
    writer = vtkPNGWriter()
    picture = shrunk(png)
    writer.SetInputData(picture.GetOutput())
    writer.SetFileName(baseline)
    writer.Write()
    return 0


def matches_baseline(png, baseline, work):
    """vtkTesting's regression test of the screenshot, shrunk, against the baseline (threshold
    10, as Testing/Rendering); a failure leaves the shrunk screenshot in work."""
    from vtkmodules.vtkTestingRendering import vtkTesting
    if not os.path.exists(png):
        print("no screenshot " + png)
        return False
    testing = vtkTesting()
    for a in ("-V", baseline, "-T", work):
        testing.AddArgument(a)
    ok = testing.RegressionTest(shrunk(png), 10.0) == vtkTesting.PASSED
    print("%s: %s the baseline %s" % (png, "matches" if ok else "DOES NOT MATCH", baseline))
    return ok


def compare(args):
    os.makedirs(args.work, exist_ok=True)
    failures = 0
    for journal in args.journals:
        name = os.path.splitext(os.path.basename(journal))[0]
        with open(journal) as f:
            actions = json.load(f)["actions"]
        ours = os.path.join(args.work, name + ".tfd.json")
        theirs = os.path.join(args.work, name + ".designer.json")
        for path in (ours, theirs):
            if os.path.exists(path):
                os.remove(path)
        write(replay(actions), ours)
        command = [args.designer, "--replay", journal, "--save", theirs, "--quit",
                   "--no-recover", "--session-dir", args.work]
        shot = os.path.join(args.work, name + ".png")
        if args.baseline and journal == args.journals[0]:
            command += ["--screenshot", shot]
        run = subprocess.run(command, capture_output=True, text=True, timeout=120)
        sys.stdout.write(run.stdout + run.stderr)
        if run.returncode != 0:
            print("%s: tfd-designer exited with %d" % (name, run.returncode))
            failures += 1
            continue
        with open(ours, "rb") as a, open(theirs, "rb") as b:
            same = a.read() == b.read()
        print("%s: %d actions, %s" % (name, len(actions), "same file" if same else "DIFFERENT"))
        if not same:
            subprocess.run(["diff", ours, theirs])
            failures += 1
    if args.baseline:
        failures += 0 if matches_baseline(
            os.path.join(args.work, os.path.splitext(os.path.basename(args.journals[0]))[0] + ".png"),
            args.baseline, args.work) else 1
    if args.expect:
        # The first journal builds a design file by hand: it must be that file, as tfd writes it.
        d = tfd.tfdDesign()
        if not d.ReadFile(args.expect):
            raise Failed(d.GetLastError())
        first = os.path.splitext(os.path.basename(args.journals[0]))[0]
        with open(os.path.join(args.work, first + ".designer.json")) as f:
            if f.read() != d.WriteString():
                print("%s does not rebuild %s" % (first, args.expect))
                failures += 1
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    c = sub.add_parser("compare")
    c.add_argument("--designer", required=True)
    c.add_argument("--work", required=True)
    c.add_argument("--expect")
    c.add_argument("--baseline")
    c.add_argument("journals", nargs="+")
    b = sub.add_parser("baseline")
    b.add_argument("screenshot")
    b.add_argument("baseline")
    args = parser.parse_args()
    if args.command == "baseline":
        return write_baseline(args.screenshot, args.baseline)
    return compare(args)


if __name__ == "__main__":
    sys.exit(main())
