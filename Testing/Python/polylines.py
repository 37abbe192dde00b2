"""Shared by the Python tests: a vtkPolyData holding one polyline (a stroke)."""

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData


def polyline(points):
    """One polyline through the given (x, y) points, in world coordinates, z = 0."""
    data = vtkPolyData()
    pts = vtkPoints()
    lines = vtkCellArray()
    lines.InsertNextCell(len(points))
    for x, y in points:
        lines.InsertCellPoint(pts.InsertNextPoint(x, y, 0.0))
    data.SetPoints(pts)
    data.SetLines(lines)
    return data
