"""Writes the small inputs of the tfd paint command-line tests (Testing/Cli/CMakeLists.txt):
tiny.png, a 16 x 12 grey ramp, and nan_16x12.vti, a field on its grid whose tensor at one point
is NaN. Run with /usr/bin/python3 (VTK's Python) in this folder."""
import math

import vtk

image = vtk.vtkImageData()
image.SetDimensions(16, 12, 1)
image.AllocateScalars(vtk.VTK_UNSIGNED_CHAR, 1)
for j in range(12):
    for i in range(16):
        image.SetScalarComponentFromDouble(i, j, 0, 0, 16 * i + 4 * j)
png = vtk.vtkPNGWriter()
png.SetInputData(image)
png.SetFileName("tiny.png")
png.Write()

field = vtk.vtkImageData()
field.SetDimensions(16, 12, 1)
tensors = vtk.vtkDoubleArray()
tensors.SetName("Tensors")
tensors.SetNumberOfComponents(9)
for k in range(16 * 12):
    xx = math.nan if k == 37 else 1.0
    tensors.InsertNextTuple([xx, 0, 0, 0, 0, 0, 0, 0, 0])
field.GetPointData().SetTensors(tensors)
writer = vtk.vtkXMLImageDataWriter()
writer.SetInputData(field)
writer.SetDataModeToAscii()
writer.SetFileName("nan_16x12.vti")
writer.Write()
