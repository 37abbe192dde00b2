"""What every pvpython/pvbatch script of TFD does first: ParaView's Python first on the path, and
the TFD plugin loaded (docs/paraview.md).

Import it before paraview: Debian's pvpython puts the system VTK's Python (python3-vtk9's
vtkmodules, found next to ParaView's libraries) ahead of PYTHONPATH, where ParaView's own is
when python3-paraview is only unpacked; mixing the two crashes at import.
"""
import os
import sys

for entry in reversed(os.environ.get("PYTHONPATH", "").split(os.pathsep)):
    if entry:
        sys.path.insert(0, entry)

# The field's tensors, named: a filter created before its input has run has no default array yet.
TENSORS = ["POINTS", "Tensors"]


def plugin_path(given=None):
    """The plugin library: given, TFD_PARAVIEW_PLUGIN's, or the build tree's (build-paraview/)."""
    if given:
        return given
    if os.environ.get("TFD_PARAVIEW_PLUGIN"):
        return os.environ["TFD_PARAVIEW_PLUGIN"]
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    return os.path.join(root, "build-paraview", "lib", "paraview-5.11", "plugins", "TFD", "TFD.so")


def load_plugin(given=None):
    """Loads the plugin (on every rank under pvbatch); exits with a message if it is missing."""
    from paraview.simple import LoadPlugin

    path = plugin_path(given)
    if not os.path.isfile(path):
        raise SystemExit("no TFD plugin at %s: build it (docs/paraview.md)" % path)
    LoadPlugin(path, remote=True)
    return path
