"""A picture of a designed field in ParaView: the field, its degenerate points and separatrices.

Runs in the GUI (`paraview --script=Utilities/paraview/screenshot.py`) and in pvpython alike;
the design, the picture and its size come from the environment, since the GUI passes no
arguments to its script: TFD_SCREENSHOT_DESIGN (default Data/Designs/default.json),
TFD_SCREENSHOT (default paraview.png), TFD_SCREENSHOT_SIZE ("400 300"). The GUI exits once the
picture is written.
"""
import os
import sys

# The GUI runs the script's text, without __file__: TFD_SOURCE_DIR (or the working directory)
# is then the project's root.
try:
    ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
except NameError:
    ROOT = os.environ.get("TFD_SOURCE_DIR", os.getcwd())
sys.path.insert(0, os.path.join(ROOT, "Utilities", "paraview"))
import tfd_paraview  # noqa: E402 (first: ParaView's Python on the path)


def picture(design, output, size):
    tfd_paraview.load_plugin()
    from paraview import simple

    field = simple.TFDDesignFile(FileName=design)
    points = simple.TFDDegeneratePoints(Input=field, Tensors=tfd_paraview.TENSORS)
    separatrices = simple.TFDSeparatrices(Input=field, DegeneratePoints=points,
                                          Tensors=tfd_paraview.TENSORS)
    view = simple.GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    shown = simple.Show(field, view)
    shown.Representation = "Slice"
    simple.ColorBy(shown, ("POINTS", "Tensors", "Magnitude"))
    shown.LookupTable = simple.GetColorTransferFunction("Tensors")
    shown.LookupTable.ApplyPreset("Grayscale", True)
    lines = simple.Show(separatrices, view)
    lines.ColorArrayName = ["POINTS", ""]
    lines.AmbientColor = lines.DiffuseColor = [0.1, 0.3, 0.9]
    lines.LineWidth = 2.0
    dots = simple.Show(points, view)
    dots.ColorArrayName = ["POINTS", ""]
    dots.AmbientColor = dots.DiffuseColor = [0.9, 0.1, 0.1]
    dots.SetRepresentationType("Points")
    dots.PointSize = 9.0
    dots.RenderPointsAsSpheres = 1
    view.ViewSize = list(size)
    view.InteractionMode = "2D"
    simple.ResetCamera(view)
    bounds = field.GetDataInformation().GetBounds()
    view.CameraFocalPoint = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, 0.0]
    view.CameraPosition = view.CameraFocalPoint[:2] + [10.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelScale = 0.51 * max(bounds[3] - bounds[2],
                                          (bounds[1] - bounds[0]) * size[1] / size[0])
    simple.SaveScreenshot(output, view, ImageResolution=list(size))
    return output


def main():
    design = os.environ.get("TFD_SCREENSHOT_DESIGN", os.path.join(ROOT, "Data", "Designs", "default.json"))
    output = os.environ.get("TFD_SCREENSHOT", "paraview.png")
    size = [int(v) for v in os.environ.get("TFD_SCREENSHOT_SIZE", "400 300").split()]
    print("wrote", picture(design, output, size))


main()
