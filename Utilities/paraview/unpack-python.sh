#!/usr/bin/env bash
# Unpacks Debian's python3-paraview (pvpython, ParaView's Python modules and its VTK's wrapping
# hierarchy) into DIR without installing it: installed, it would replace python3-vtk9, whose
# vtkmodules the system VTK (and `import tfd`) needs. The plugin's configure runs this once;
# pvpython and pvbatch then get DIR/usr/lib/python3/dist-packages on PYTHONPATH.
#
#   Utilities/paraview/unpack-python.sh DIR
set -euo pipefail
dir=${1:?usage: $0 DIR}
mkdir -p "$dir"
cd "$dir"
if [ ! -f usr/lib/python3/dist-packages/paraview/__init__.py ]; then
  rm -f python3-paraview_*.deb
  apt-get download python3-paraview >/dev/null 2>&1 || {
    echo "cannot download python3-paraview (apt-get download): it is needed unpacked, not installed" >&2
    exit 1
  }
  dpkg -x python3-paraview_*.deb .
  rm -f python3-paraview_*.deb
fi
echo "$dir/usr/lib/python3/dist-packages"
