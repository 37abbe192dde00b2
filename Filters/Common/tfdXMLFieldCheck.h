// tfdXMLFieldCheck: what in a VTK XML field file (.vti, .vtp) would crash VTK 9.1's own readers,
// found by fuzzing them, checked before a reader is given the file.
#ifndef tfdXMLFieldCheck_h
#define tfdXMLFieldCheck_h

#include "tfdFiltersCommonModule.h" // for export macro

#include <istream>
#include <string>

namespace tfd
{
/// A file may declare arrays of up to XMLFieldExpansion times its own size in bytes (zlib, VTK's
/// default compressor, expands at most 1032 times), and never less than XMLFieldMinimumBudget.
constexpr long long XMLFieldExpansion = 2048;
constexpr long long XMLFieldMinimumBudget = 64LL << 20;

/// Reads the XML of the file from `in` and returns what makes it unsafe for VTK's readers, or
/// nothing: a data section that names two arrays alike (vtkXMLPolyDataReader dereferences a null
/// array), a WholeExtent or piece Extent that is not six integers with min <= max on each axis,
/// or a piece outside the WholeExtent (vtkXMLStructuredDataReader copies a negative length), a
/// NumberOfComponents that is not an integer from 1 to 1024 (the reader loops on one that
/// overflows), or counts of points, cells and tuples whose arrays would need more bytes than the
/// budget above (the reader allocates them before it reads a value). XML the parser cannot read
/// gives nothing: the reader reports that in its own words.
TFDFILTERSCOMMON_EXPORT std::string XMLFieldProblem(std::istream& in);
} // namespace tfd

#endif
