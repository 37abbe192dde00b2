// tfdXMLFieldCheck: what in a VTK XML field file (.vti, .vtp) would crash VTK 9.1's own readers,
// found by fuzzing them, checked before a reader is given the file.
#ifndef tfdXMLFieldCheck_h
#define tfdXMLFieldCheck_h

#include "tfdFiltersCommonModule.h" // for export macro

#include <istream>
#include <string>

namespace tfd
{
/// Reads the XML of the file from `in` and returns what makes it unsafe for VTK's readers, or
/// nothing: a data section that names two arrays alike (vtkXMLPolyDataReader dereferences a null
/// array), a WholeExtent or piece Extent that is not six integers with min <= max on each axis,
/// or a piece outside the WholeExtent (vtkXMLStructuredDataReader copies a negative length). XML
/// the parser cannot read gives nothing: the reader reports that in its own words.
TFDFILTERSCOMMON_EXPORT std::string XMLFieldProblem(std::istream& in);
} // namespace tfd

#endif
