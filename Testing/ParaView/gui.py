"""Run by the ParaView GUI: paraview --script=gui.py (under Xvfb; label paraview). Loads the
plugin, opens a design file with File > Open's reader, shows the field, its degenerate points
and separatrices, saves a screenshot and compares it with the baseline (TFD_GUI_BASELINE;
TFD_GUI_OUTPUT is where the screenshot goes), then quits with the result.
"""
import os
import sys

import tfd_paraview  # first: ParaView's Python on the path

tfd_paraview.load_plugin()
from paraview import simple  # noqa: E402
from paraview.vtk.util.misc import vtkGetTempDir  # noqa: E402,F401
from vtkmodules.vtkImagingCore import vtkImageDifference  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402
from vtkmodules.vtkCommonCore import vtkOutputWindow  # noqa: E402

design = os.environ["TFD_GUI_DESIGN"]
out, baseline = os.environ["TFD_GUI_OUTPUT"], os.environ["TFD_GUI_BASELINE"]
reader = simple.OpenDataFile(design)
if reader is None or reader.GetXMLName() != "tfdDesignReader":
    print("File > Open did not pick the TFD design reader for", design)
    os._exit(1)
view = simple.GetActiveViewOrCreate("RenderView")
view.ViewSize = [800, 600]
view.OrientationAxesVisibility = 0
view.Background = [1.0, 1.0, 1.0]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
field = simple.Show(reader, view)
simple.ColorBy(field, ("POINTS", "Anisotropy"))
field.SetScalarBarVisibility(view, False)
points = simple.TFDDegeneratePoints(Input=reader, Tensors=tfd_paraview.TENSORS)
shown = simple.Show(points, view)
shown.SetRepresentationType("Points")
shown.PointSize = 12
shown.RenderPointsAsSpheres = 1
simple.ColorBy(shown, ("POINTS", "Type"))
shown.SetScalarBarVisibility(view, False)
separatrices = simple.TFDSeparatrices(Input=reader, DegeneratePoints=points,
                                      Tensors=tfd_paraview.TENSORS)
lines = simple.Show(separatrices, view)
simple.ColorBy(lines, None)
lines.AmbientColor = lines.DiffuseColor = [0.1, 0.1, 0.1]
lines.LineWidth = 2
view.InteractionMode = "2D"
simple.ResetCamera(view)
simple.Render(view)
simple.SaveScreenshot(out, view, ImageResolution=[800, 600])

images = []
for path in (out, baseline):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    images.append(r.GetOutput())
diff = vtkImageDifference()
diff.SetInputData(images[0])
diff.SetImageData(images[1])
diff.Update()
error = diff.GetThresholdedError()
print("screenshot %s against %s: thresholded error %.3f" % (out, baseline, error))
sys.stdout.flush()
os._exit(0 if error <= 10.0 else 1)
