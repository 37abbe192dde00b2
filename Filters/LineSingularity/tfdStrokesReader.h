/**
 * @class   tfdStrokesReader
 * @brief   reads a strokes file (.json, docs/strokes.md) into polylines
 *
 * The strokes a user drew over a reference image, in drawing order, one polyline each (cell
 * order = stroke order), in the world coordinates of that image as VTK's image readers give it:
 * origin 0, spacing 1, row 0 at the bottom, so a stroke at pixel row r lies at
 * y = ImageHeight - 1 - r. Connected to tfdStrokeSegmentation's strokes port (or the field
 * filters') on that image, the strokes are the file's. The file's spline changes are not read
 * here: tfdStrokeSegmentation's StrokesFileName applies those. ParaView's File > Open uses this
 * reader for strokes files. An unreadable or malformed file is an error naming the JSON path,
 * with an empty output.
 *
 * @sa tfdStrokeSegmentation
 */
#ifndef tfdStrokesReader_h
#define tfdStrokesReader_h

#include "tfdFiltersLineSingularityModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class TFDFILTERSLINESINGULARITY_EXPORT tfdStrokesReader : public vtkPolyDataAlgorithm
{
public:
  static tfdStrokesReader* New();
  vtkTypeMacro(tfdStrokesReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The strokes file to read. Default: none (an error when the pipeline runs).
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * The height in pixels of the image the strokes were drawn on. Default 0: unknown, read as 1
   * (the top-left pixel centre at the origin, y = -row).
   */
  vtkSetClampMacro(ImageHeight, int, 0, 1 << 20);
  vtkGetMacro(ImageHeight, int);
  ///@}

  /**
   * 1 if the file looks like a strokes file (a JSON document with "strokes"), else 0.
   */
  static int CanReadFile(const char* fileName);

protected:
  tfdStrokesReader();
  ~tfdStrokesReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  int ImageHeight = 0;

private:
  tfdStrokesReader(const tfdStrokesReader&) = delete;
  void operator=(const tfdStrokesReader&) = delete;
};

#endif
