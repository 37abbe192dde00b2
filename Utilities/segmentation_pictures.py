#!/usr/bin/env python3
"""Renders the pictures of docs/strokes.md's segmentation half with tfd's own filters: the region
image, the boundaries with their key points, and the splines coloured by type, for an image and
its strokes file from Data/Images, with the given Tau and Gamma.

    xvfb-run -a env PYTHONPATH=build/lib/python3.11/dist-packages \\
        /usr/bin/python3 Utilities/segmentation_pictures.py touching 80 3 docs/images
"""

import os
import sys

import tfd
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkImagingCore import vtkImageMapToColors
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkImageActor, vtkPolyDataMapper,
                                         vtkRenderWindow, vtkRenderer, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL render window)

# Region colours (0 = outside every region: transparent) and spline type colours.
REGION_COLOURS = [(0, 0, 0, 0), (0.95, 0.3, 0.2, 0.6), (0.2, 0.5, 1.0, 0.6), (0.3, 0.9, 0.3, 0.6)]
TYPE_COLOURS = {0: (1.0, 0.1, 0.9), 1: (1.0, 0.85, 0.0), 2: (0.1, 0.9, 1.0)}  # dual, single, separatrix


def render(image, actors, path, scale=4):
    dims = image.GetDimensions()
    renderer = vtkRenderer()
    background = vtkImageActor()
    background.GetMapper().SetInputData(image)
    background.SetOpacity(0.8)
    renderer.AddActor(background)
    for a in actors:
        renderer.AddActor(a)
    renderer.ResetCamera()
    camera = renderer.GetActiveCamera()
    camera.ParallelProjectionOn()
    bounds = image.GetBounds()
    camera.SetParallelScale(0.5 * (bounds[3] - bounds[2] + 1))
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(scale * dims[0], scale * dims[1])
    window.AddRenderer(renderer)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def lines_actor(polydata, width, colour=None, by_type=False):
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(polydata)
    if by_type:
        table = vtkLookupTable()
        table.SetNumberOfTableValues(3)
        table.SetTableRange(0, 2)
        for k, c in TYPE_COLOURS.items():
            table.SetTableValue(k, *c, 1.0)
        table.Build()
        mapper.SetLookupTable(table)
        mapper.SetScalarModeToUseCellFieldData()
        mapper.SelectColorArray("Type")
        mapper.SetScalarRange(0, 2)
        mapper.ScalarVisibilityOn()
    else:
        mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetLineWidth(width)
    actor.GetProperty().SetPointSize(3 * width)
    actor.GetProperty().RenderPointsAsSpheresOn()
    if colour:
        actor.GetProperty().SetColor(*colour)
    actor.SetPosition(0, 0, 0.1)
    return actor


def segment(name, tau, gamma):
    """Data/Images/<name>.png segmented with its strokes file: (image, segmentation, strokes path)."""
    here = os.path.dirname(os.path.abspath(__file__))
    data = os.path.join(here, "..", "Data", "Images")
    reader = vtkPNGReader()
    reader.SetFileName(os.path.join(data, name + ".png"))
    reader.Update()
    seg = tfd.tfdStrokeSegmentation()
    seg.SetInputConnection(reader.GetOutputPort())
    seg.SetStrokesFileName(os.path.join(data, name + ".json"))
    seg.SetTau(tau)
    seg.SetGamma(gamma)
    seg.Update()
    return reader.GetOutput(), seg, os.path.join(data, name + ".json")


def main(name, tau, gamma, folder):
    image, seg, _ = segment(name, tau, gamma)

    # 1. The region image over the reference image.
    table = vtkLookupTable()
    table.SetNumberOfTableValues(len(REGION_COLOURS))
    table.SetTableRange(0, len(REGION_COLOURS) - 1)
    for k, c in enumerate(REGION_COLOURS):
        table.SetTableValue(k, *c)
    table.Build()
    colours = vtkImageMapToColors()
    colours.SetInputConnection(seg.GetOutputPort(0))
    colours.SetLookupTable(table)
    colours.SetOutputFormatToRGBA()
    colours.Update()
    regions = vtkImageActor()
    regions.GetMapper().SetInputConnection(colours.GetOutputPort())
    regions.SetPosition(0, 0, 0.05)
    render(image, [regions], os.path.join(folder, name + "-regions.png"))

    # 2. Boundaries (white) with their key points (red vertices).
    boundaries = seg.GetBoundaryOutput()
    render(image, [lines_actor(boundaries, 2, (1, 1, 1)),
                   key_points_actor(boundaries)], os.path.join(folder, name + "-keypoints.png"))

    # 3. Splines coloured by type: single yellow, separatrix cyan, dual magenta.
    render(image, [lines_actor(seg.GetSplineOutput(), 3, by_type=True)],
           os.path.join(folder, name + "-splines.png"))


def key_points_actor(boundaries):
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    verts = vtkPolyData()
    verts.SetPoints(boundaries.GetPoints())
    verts.SetVerts(boundaries.GetVerts())
    actor = lines_actor(verts, 3, (1.0, 0.1, 0.1))
    actor.SetPosition(0, 0, 0.2)
    return actor


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4])
