#include "tfdXMLFieldCheck.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"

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

std::string Problem(vtkXMLDataElement* element, const int* whole)
{
  std::set<std::string> names;
  int extent[6];
  int wholeExtent[6]; // lives while the element's children are checked
  const bool structured = Named(element, "ImageData") || Named(element, "RectilinearGrid") ||
    Named(element, "StructuredGrid");
  if (structured)
  {
    if (!ReadExtent(element, "WholeExtent", wholeExtent))
    {
      return std::string(element->GetName()) + " has no WholeExtent of six integers, min <= max";
    }
    whole = wholeExtent;
  }
  if (whole && Named(element, "Piece"))
  {
    if (!ReadExtent(element, "Extent", extent))
    {
      return "a piece has no Extent of six integers, min <= max";
    }
    for (int a = 0; a < 3; ++a)
    {
      if (extent[2 * a] < whole[2 * a] || extent[2 * a + 1] > whole[2 * a + 1])
      {
        return "a piece's Extent lies outside the WholeExtent";
      }
    }
  }
  for (int i = 0; i < element->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* child = element->GetNestedElement(i);
    const char* name = child->GetAttribute("Name");
    if (Named(child, "DataArray") && name && !names.insert(name).second)
    {
      return std::string(element->GetName() ? element->GetName() : "a section") +
        " names two arrays " + name;
    }
    const std::string nested = Problem(child, whole);
    if (!nested.empty())
    {
      return nested;
    }
  }
  return {};
}
} // namespace

std::string XMLFieldProblem(std::istream& in)
{
  vtkNew<vtkXMLDataParser> parser;
  // The reader reports XML it cannot parse in its own words; the parser's report is not needed.
  vtkNew<vtkCallbackCommand> ignore;
  parser->AddObserver(vtkCommand::ErrorEvent, ignore);
  parser->SetStream(&in);
  if (!parser->Parse() || !parser->GetRootElement())
  {
    return {};
  }
  return Problem(parser->GetRootElement(), nullptr);
}

} // namespace tfd
