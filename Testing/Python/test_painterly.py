"""tfdPainterlyRendering from Python: an image and the stroke design of it in, a painting whose
background keeps to the coarse layer, and its strokes, out; errors as VTK errors."""

import unittest

import tfd
from test_stroke_fields import stripes
from vtkmodules.vtkCommonCore import vtkCommand, vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkImageData


class Painterly(unittest.TestCase):
    def test_regions_keep_the_background_to_the_coarse_layer(self):
        image = stripes(64, 48, 0.5)
        edges = tfd.tfdImageEdgeField()
        edges.SetInputData(image)
        regions = vtkImageData()
        regions.SetDimensions(64, 48, 1)
        labels = vtkIntArray()
        labels.SetName("RegionId")
        labels.SetNumberOfTuples(64 * 48)
        for k in range(64 * 48):
            labels.SetValue(k, 1 if (k % 64) < 32 else 0)  # the left half a region
        regions.GetPointData().AddArray(labels)
        paint = tfd.tfdPainterlyRendering()
        paint.SetInputData(image)
        paint.SetFieldConnection(edges.GetOutputPort())
        paint.SetRegionsData(regions)
        paint.Update()
        painting = paint.GetOutput()
        self.assertEqual(painting.GetDimensions(), (64, 48, 1))
        self.assertEqual(painting.GetPointData().GetScalars().GetNumberOfComponents(), 3)
        strokes = paint.GetStrokeOutput()
        layer = strokes.GetCellData().GetArray("Layer")
        fine_right = 0
        for c in range(strokes.GetNumberOfCells()):
            ids = strokes.GetCell(c).GetPointIds()
            x = max(strokes.GetPoint(ids.GetId(k))[0] for k in range(ids.GetNumberOfIds()))
            if layer.GetValue(c) > 0 and x > 32.5:
                fine_right += 1
        self.assertEqual(fine_right, 0)
        self.assertGreater(max(layer.GetValue(c) for c in range(strokes.GetNumberOfCells())), 0)

    def test_a_field_on_another_grid_is_an_error(self):
        edges = tfd.tfdImageEdgeField()
        edges.SetInputData(stripes(30, 20, 0.0))
        paint = tfd.tfdPainterlyRendering()
        paint.SetInputData(stripes(31, 20, 0.0))
        paint.SetFieldConnection(edges.GetOutputPort())
        errors = []
        paint.AddObserver(vtkCommand.ErrorEvent, lambda obj, event: errors.append(event))
        paint.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda obj, event: None)
        paint.Update()
        self.assertEqual(len(errors), 1)
        self.assertEqual(paint.GetOutput().GetNumberOfPoints(), 0)


if __name__ == "__main__":
    unittest.main()
