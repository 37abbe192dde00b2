#include "tfdXMLFieldCheck.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <set>

namespace tfd
{

namespace
{
bool Named(vtkXMLDataElement* e, const char* name)
{
  return e->GetName() && std::strcmp(e->GetName(), name) == 0;
}

// A whole decimal integer, nothing before or after it and no overflow.
bool ParseInteger(const char* text, long long& value)
{
  if (!text)
  {
    return false;
  }
  while (*text == ' ')
  {
    ++text;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(text, &end, 10);
  if (end == text || errno == ERANGE)
  {
    return false;
  }
  while (*end == ' ')
  {
    ++end;
  }
  return *end == '\0';
}

// An extent attribute: six integers, min <= max on each axis.
bool ReadExtent(vtkXMLDataElement* e, const char* attribute, int extent[6])
{
  if (e->GetVectorAttribute(attribute, 6, extent) != 6)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (extent[2 * a] > extent[2 * a + 1])
    {
      return false;
    }
  }
  return true;
}

// The bytes of one value of a DataArray's type (8 where the type is unknown or a string).
long long ValueBytes(vtkXMLDataElement* array)
{
  const char* type = array->GetAttribute("type");
  if (!type)
  {
    return 8;
  }
  const std::string t(type);
  if (t == "Int8" || t == "UInt8" || t == "Char")
  {
    return 1;
  }
  if (t == "Int16" || t == "UInt16")
  {
    return 2;
  }
  if (t == "Int32" || t == "UInt32" || t == "Float32")
  {
    return 4;
  }
  return 8;
}

struct Walk
{
  long long budget = 0;   // the most bytes of arrays the file may declare
  long long declared = 0; // what its arrays declare so far
  const int* whole = nullptr;
  long long points = 0; // of the piece being walked
  long long cells = 0;
};

// The piece's numbers of points and cells, from its attributes or its extent.
std::string ReadPiece(vtkXMLDataElement* piece, Walk& walk)
{
  walk.points = 0;
  walk.cells = 0;
  if (walk.whole)
  {
    int extent[6];
    if (!ReadExtent(piece, "Extent", extent))
    {
      return "a piece has no Extent of six integers, min <= max";
    }
    walk.points = 1;
    walk.cells = 1;
    for (int a = 0; a < 3; ++a)
    {
      if (extent[2 * a] < walk.whole[2 * a] || extent[2 * a + 1] > walk.whole[2 * a + 1])
      {
        return "a piece's Extent lies outside the WholeExtent";
      }
      const long long n = static_cast<long long>(extent[2 * a + 1]) - extent[2 * a];
      if (n + 1 > walk.budget / walk.points) // checked before the product could overflow
      {
        return "a piece's Extent holds more points than the file could";
      }
      walk.points *= n + 1;
      walk.cells *= std::max(1LL, n);
    }
    return {};
  }
  for (const char* count : { "NumberOfPoints", "NumberOfCells", "NumberOfVerts", "NumberOfLines",
         "NumberOfStrips", "NumberOfPolys" })
  {
    const char* text = piece->GetAttribute(count);
    long long n = 0;
    if (text && (!ParseInteger(text, n) || n < 0 || n > walk.budget))
    {
      return std::string("a piece's ") + count + " is not a count the file could hold";
    }
    (std::strcmp(count, "NumberOfPoints") == 0 ? walk.points : walk.cells) += n;
  }
  return {};
}

// The tuples a reader allocates for an array of `section` (Points, PointData, CellData, ...).
long long Tuples(vtkXMLDataElement* section, const Walk& walk)
{
  if (Named(section, "Points") || Named(section, "PointData"))
  {
    return walk.points;
  }
  if (Named(section, "CellData") || Named(section, "Cells") || Named(section, "Verts") ||
    Named(section, "Lines") || Named(section, "Strips") || Named(section, "Polys"))
  {
    return walk.cells + 1; // offsets have one more
  }
  return 0;
}

std::string CheckArray(vtkXMLDataElement* section, vtkXMLDataElement* array, Walk& walk)
{
  long long components = 1;
  const char* text = array->GetAttribute("NumberOfComponents");
  if (text && (!ParseInteger(text, components) || components < 1 || components > 1024))
  {
    const std::string shown(text, std::min<std::size_t>(std::strlen(text), 24));
    return "an array's NumberOfComponents \"" + shown + (shown.size() < std::strlen(text) ? "..." : "") +
      "\" is not an integer from 1 to 1024";
  }
  long long tuples = Tuples(section, walk);
  long long given = 0;
  if (ParseInteger(array->GetAttribute("NumberOfTuples"), given))
  {
    if (given < 0 || given > walk.budget)
    {
      return "an array's NumberOfTuples is not a count the file could hold";
    }
    tuples = std::max(tuples, given);
  }
  walk.declared += tuples * components * ValueBytes(array); // tuples <= 6 budgets: no overflow
  if (walk.declared > walk.budget)
  {
    return "its arrays declare more values than the file could hold (" +
      std::to_string(walk.declared) + " bytes)";
  }
  return {};
}

std::string Problem(vtkXMLDataElement* element, Walk& walk)
{
  std::set<std::string> names;
  int wholeExtent[6]; // lives while the element's children are checked
  const bool structured = Named(element, "ImageData") || Named(element, "RectilinearGrid") ||
    Named(element, "StructuredGrid");
  if (structured)
  {
    if (!ReadExtent(element, "WholeExtent", wholeExtent))
    {
      return std::string(element->GetName()) + " has no WholeExtent of six integers, min <= max";
    }
    walk.whole = wholeExtent;
  }
  if (Named(element, "Piece"))
  {
    const std::string piece = ReadPiece(element, walk);
    if (!piece.empty())
    {
      return piece;
    }
  }
  for (int i = 0; i < element->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* child = element->GetNestedElement(i);
    const bool array = Named(child, "DataArray") || Named(child, "Array");
    const char* name = child->GetAttribute("Name");
    if (array && name && !names.insert(name).second)
    {
      return std::string(element->GetName() ? element->GetName() : "a section") +
        " names two arrays " + name;
    }
    std::string nested = array ? CheckArray(element, child, walk) : std::string();
    if (nested.empty())
    {
      nested = Problem(child, walk);
    }
    if (!nested.empty())
    {
      return nested;
    }
  }
  if (structured)
  {
    walk.whole = nullptr;
  }
  return {};
}

// The size of the stream, which is left where it was; 0 where it cannot be told.
long long StreamBytes(std::istream& in)
{
  const std::istream::pos_type start = in.tellg();
  if (start == std::istream::pos_type(-1) || !in.seekg(0, std::ios::end))
  {
    in.clear();
    return 0;
  }
  const long long bytes = static_cast<long long>(in.tellg() - start);
  in.seekg(start);
  return std::max(0LL, bytes);
}
} // namespace

std::string XMLFieldProblem(std::istream& in)
{
  Walk walk;
  walk.budget = std::max(XMLFieldMinimumBudget, XMLFieldExpansion * StreamBytes(in));
  vtkNew<vtkXMLDataParser> parser;
  // The reader reports XML it cannot parse in its own words; the parser's report is not needed.
  vtkNew<vtkCallbackCommand> ignore;
  parser->AddObserver(vtkCommand::ErrorEvent, ignore);
  parser->SetStream(&in);
  if (!parser->Parse() || !parser->GetRootElement())
  {
    return {};
  }
  return Problem(parser->GetRootElement(), walk);
}

} // namespace tfd
