/**
 * @class   tfdDesignReader
 * @brief   reads a design file (.json) and samples its field: tfdDesignField with a file name
 *
 * The reader ParaView's File > Open uses for TFD's design files (docs/design-files.md, and
 * docs/paraview.md): it reads FileName into its own tfdDesign each time the pipeline asks for
 * information, overrides the design's grid with Resolution where that is set, and then is a
 * tfdDesignField source in every respect (pieces and ghost levels in distributed runs included;
 * its optional input is left unconnected).
 * An unreadable or malformed file is an error naming the JSON path, with an empty output.
 *
 * @sa tfdDesignField tfdDesign
 */
#ifndef tfdDesignReader_h
#define tfdDesignReader_h

#include "tfdDesignField.h"
#include "tfdFiltersDesignModule.h" // for export macro

class TFDFILTERSDESIGN_EXPORT tfdDesignReader : public tfdDesignField
{
public:
  static tfdDesignReader* New();
  vtkTypeMacro(tfdDesignReader, tfdDesignField);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The design file to read. Default: none (an error when the pipeline runs).
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * The grid to sample on, in points along x and y, instead of the design's own; 0 0 (the
   * default) keeps the design's. Each at least 2 where set.
   */
  vtkSetVector2Macro(Resolution, int);
  vtkGetVector2Macro(Resolution, int);
  ///@}

  /**
   * 1 if the file looks like a design file (a JSON document saying "tfd-design"), else 0.
   */
  static int CanReadFile(const char* fileName);

protected:
  tfdDesignReader();
  ~tfdDesignReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  int Resolution[2] = { 0, 0 };

private:
  tfdDesignReader(const tfdDesignReader&) = delete;
  void operator=(const tfdDesignReader&) = delete;
};

#endif
