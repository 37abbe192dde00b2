/**
 * @class tfdOFFReader
 * @brief Reads a triangle mesh in the Object File Format (OFF) of CGAL's data set.
 *
 * The vertices' coordinates and the triangles; colours and normals in the file are skipped.
 * A file that cannot be read, a face that is not a triangle or an id out of range is an error
 * naming the file and the line.
 */
#ifndef tfdOFFReader_h
#define tfdOFFReader_h

#include "tfdFiltersSurfaceModule.h" // for export macro

#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class TFDFILTERSSURFACE_EXPORT tfdOFFReader : public vtkPolyDataAlgorithm
{
public:
  static tfdOFFReader* New();
  vtkTypeMacro(tfdOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The file to read.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

protected:
  tfdOFFReader();
  ~tfdOFFReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  tfdOFFReader(const tfdOFFReader&) = delete;
  void operator=(const tfdOFFReader&) = delete;
};

#endif
