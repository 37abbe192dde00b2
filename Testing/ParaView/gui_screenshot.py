"""The ParaView GUI test: `paraview --script` loads the plugin, opens a design file (TFD Design
File), shows the field, its degenerate points and separatrices (Utilities/paraview/screenshot.py),
saves a screenshot, and the screenshot matches the baseline.

    gui_screenshot.py BASELINE.png OUTDIR [DESIGN.json]

Run by /usr/bin/python3 (the comparison uses the system VTK's vtkImageDifference); the GUI runs
under xvfb-run when there is no DISPLAY. A picture that differs is left in OUTDIR.
"""
import os
import subprocess
import sys

import vtk

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# vtkImageDifference's thresholded error, as vtkTesting's regression tests use it: llvmpipe's
# run-to-run noise is 0, a different design is in the thousands.
THRESHOLD = 10.0


def screenshot(design, output):
    env = dict(os.environ, TFD_SOURCE_DIR=ROOT, TFD_SCREENSHOT=output,
               TFD_SCREENSHOT_DESIGN=design, TFD_SCREENSHOT_SIZE="400 300",
               QT_QPA_PLATFORM="xcb")
    command = ["paraview", "--script=" + os.path.join(ROOT, "Utilities", "paraview", "screenshot.py"),
               "--exit"]
    if not env.get("DISPLAY"):
        command = ["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24"] + command
    if os.path.exists(output):
        os.remove(output)
    run = subprocess.run(command, env=env, timeout=300)
    if not os.path.isfile(output):
        sys.exit("gui_screenshot.py: the GUI wrote no screenshot (exit status %d)" % run.returncode)


def difference(image, baseline):
    readers = []
    for name in (image, baseline):
        reader = vtk.vtkPNGReader()
        reader.SetFileName(name)
        reader.Update()
        readers.append(reader)
    dims = [r.GetOutput().GetDimensions() for r in readers]
    if dims[0] != dims[1]:
        sys.exit("gui_screenshot.py: the screenshot is %s, the baseline %s" % (dims[0], dims[1]))
    diff = vtk.vtkImageDifference()
    diff.SetInputConnection(readers[0].GetOutputPort())
    diff.SetImageConnection(readers[1].GetOutputPort())
    diff.Update()
    return diff.GetThresholdedError()


def main(argv):
    baseline, outdir = argv[1], argv[2]
    design = argv[3] if len(argv) > 3 else os.path.join(ROOT, "Data", "Designs", "default.json")
    os.makedirs(outdir, exist_ok=True)
    output = os.path.join(outdir, "gui-" + os.path.basename(baseline))
    screenshot(design, output)
    error = difference(output, baseline)
    print("thresholded error against %s: %g (at most %g)" % (os.path.basename(baseline), error, THRESHOLD))
    return 0 if error <= THRESHOLD else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
