/**
 * tfdBrushStrokePolyData: brush strokes (BrushStroke.h, pixel frame) in and out of vtkPolyData
 * (not wrapped): one polyline per stroke in the world coordinates of the painted image, with
 * the cell arrays Width (the stroke's width, 2 radius, in world units along x), Color (unsigned
 * char R, G, B) and Layer (int, 0 the coarsest), in drawing order. A dab (a stroke of one point)
 * is its point twice.
 */
#ifndef tfdBrushStrokePolyData_h
#define tfdBrushStrokePolyData_h

#include "tfdFiltersPainterlyModule.h" // for export macro

#include "BrushStroke.h"     // for tfd::BrushStroke
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <string> // for std::string
#include <vector> // for std::vector

class vtkImageData;
class vtkPolyData;

namespace tfd
{

/// The strokes as polylines over `image` (its origin, spacing and rows, y up), points in double.
TFDFILTERSPAINTERLY_EXPORT vtkSmartPointer<vtkPolyData> BrushStrokesToPolyData(
  vtkImageData* image, const std::vector<BrushStroke>& strokes);

/// What BrushStrokesToPolyData wrote, read back over `image`. Returns "" or what is wrong: cells
/// that are not polylines, missing or wrongly sized Width, Color or Layer, values that are not
/// finite or out of range.
TFDFILTERSPAINTERLY_EXPORT std::string PolyDataToBrushStrokes(
  vtkPolyData* polydata, vtkImageData* image, std::vector<BrushStroke>& strokes);

} // namespace tfd

#endif
