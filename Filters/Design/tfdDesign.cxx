#include "tfdDesign.h"

#include "DefaultDesign.h"
#include "Design.h"
#include "DesignFile.h"
#include "Error.h"

#include "vtkObjectFactory.h"

#include <cmath>

vtkStandardNewMacro(tfdDesign);

tfdDesign::tfdDesign()
  : Design(new tfd::Design)
{
}

tfdDesign::~tfdDesign() = default;

bool tfdDesign::Fail(const std::string& message)
{
  this->LastError = message;
  vtkErrorMacro(<< message);
  return false;
}

template <typename Action>
bool tfdDesign::Attempt(Action action, bool modifies)
{
  try
  {
    action();
  }
  catch (const tfd::Error& e)
  {
    return this->Fail(e.what());
  }
  this->LastError.clear();
  if (modifies)
  {
    this->Modified();
  }
  return true;
}

bool tfdDesign::ReadFile(const char* fileName)
{
  if (!fileName || !*fileName)
  {
    return this->Fail("no design file name given");
  }
  return this->Attempt([&] { *this->Design = tfd::LoadDesign(fileName); }, true);
}

bool tfdDesign::ReadString(const char* json)
{
  return this->Attempt([&] { *this->Design = tfd::ParseDesign(json ? json : ""); }, true);
}

bool tfdDesign::WriteFile(const char* fileName)
{
  if (!fileName || !*fileName)
  {
    return this->Fail("no design file name given");
  }
  return this->Attempt([&] { tfd::SaveDesign(*this->Design, fileName); }, false);
}

std::string tfdDesign::WriteString() const
{
  return tfd::WriteDesign(*this->Design);
}

void tfdDesign::LoadDefault()
{
  *this->Design = tfd::ParseDesign(tfd::DefaultDesignJSON());
  this->LastError.clear();
  this->Modified();
}

void tfdDesign::SetBounds(double xmin, double xmax, double ymin, double ymax)
{
  tfd::Domain d = this->Design->domain;
  d.bounds = { xmin, xmax, ymin, ymax };
  const std::string why = tfd::ValidateDomain(d, tfd::MaximumDesignPoints);
  if (!why.empty())
  {
    this->Fail("SetBounds: " + why);
    return;
  }
  this->Design->domain = d;
  this->Modified();
}

void tfdDesign::GetBounds(double bounds[4]) const
{
  for (int k = 0; k < 4; ++k)
  {
    bounds[k] = this->Design->domain.bounds[k];
  }
}

void tfdDesign::SetResolution(int nx, int ny)
{
  tfd::Domain d = this->Design->domain;
  d.resolution = { nx, ny };
  const std::string why = tfd::ValidateDomain(d, tfd::MaximumDesignPoints);
  if (!why.empty())
  {
    this->Fail("SetResolution: " + why);
    return;
  }
  this->Design->domain = d;
  this->Modified();
}

void tfdDesign::GetResolution(int resolution[2]) const
{
  resolution[0] = this->Design->domain.resolution[0];
  resolution[1] = this->Design->domain.resolution[1];
}

void tfdDesign::SetDecay(double decay)
{
  if (!(decay >= 0.0) || !std::isfinite(decay))
  {
    this->Fail("SetDecay: decay must be a finite number >= 0");
    return;
  }
  this->Design->decay = decay;
  this->Modified();
}

double tfdDesign::GetDecay() const
{
  return this->Design->decay;
}

void tfdDesign::SetCombine(const char* combine)
{
  if (!combine || !tfd::ParseCombination(combine, this->Design->combine))
  {
    this->Fail(std::string("SetCombine: unknown combination '") + (combine ? combine : "") +
      "' (expected sum or exact)");
    return;
  }
  this->Modified();
}

const char* tfdDesign::GetCombine() const
{
  return tfd::CombinationName(this->Design->combine);
}

int tfdDesign::AddElement(const char* type, double x, double y)
{
  tfd::DesignElement e;
  if (!type || !tfd::ParseElementType(type, e.type))
  {
    this->Fail(std::string("AddElement: unknown element type '") + (type ? type : "") +
      "' (expected wedge, trisector, node, center, saddle, regular or order)");
    return -1;
  }
  e.center = { x, y };
  const std::string why = tfd::ValidateElement(e);
  if (!why.empty())
  {
    this->Fail("AddElement: " + why);
    return -1;
  }
  this->Design->elements.push_back(e);
  this->Modified();
  return static_cast<int>(this->Design->elements.size()) - 1;
}

int tfdDesign::AddRegularElement(double x, double y, double dx, double dy, double magnitude)
{
  const int i = this->AddElement("regular", x, y);
  if (i >= 0)
  {
    this->SetElementDirection(i, dx, dy);
    this->SetElementMagnitude(i, magnitude);
  }
  return i;
}

int tfdDesign::AddOrderElement(double x, double y, int order, double a, double b, double c, double d)
{
  const int i = this->AddElement("order", x, y);
  if (i >= 0)
  {
    this->SetElementOrder(i, order);
    this->SetElementMatrix(i, a, b, c, d);
  }
  return i;
}

template <typename Edit>
void tfdDesign::EditElement(int i, const char* what, Edit edit)
{
  if (i < 0 || i >= this->GetNumberOfElements())
  {
    this->Fail(std::string(what) + ": no element " + std::to_string(i) + " (the design has " +
      std::to_string(this->GetNumberOfElements()) + ")");
    return;
  }
  tfd::DesignElement e = this->Design->elements[i];
  edit(e);
  const std::string why = tfd::ValidateElement(e);
  if (!why.empty())
  {
    this->Fail(std::string(what) + ": " + why);
    return;
  }
  this->Design->elements[i] = e;
  this->LastError.clear();
  this->Modified();
}

void tfdDesign::SetElementCenter(int i, double x, double y)
{
  this->EditElement(i, "SetElementCenter", [&](tfd::DesignElement& e) { e.center = { x, y }; });
}

void tfdDesign::SetElementRotation(int i, double radians)
{
  this->EditElement(i, "SetElementRotation", [&](tfd::DesignElement& e) { e.rotation = radians; });
}

void tfdDesign::SetElementScale(int i, double scale)
{
  this->EditElement(i, "SetElementScale", [&](tfd::DesignElement& e) { e.scale = scale; });
}

void tfdDesign::SetElementDecay(int i, double decay)
{
  this->EditElement(i, "SetElementDecay", [&](tfd::DesignElement& e) { e.decay = decay; });
}

void tfdDesign::UseDesignDecay(int i)
{
  this->EditElement(i, "UseDesignDecay", [&](tfd::DesignElement& e) { e.decay.reset(); });
}

void tfdDesign::SetElementTwist(int i, double radians)
{
  this->EditElement(i, "SetElementTwist", [&](tfd::DesignElement& e) { e.twist = radians; });
}

void tfdDesign::SetElementDirection(int i, double dx, double dy)
{
  this->EditElement(
    i, "SetElementDirection", [&](tfd::DesignElement& e) { e.direction = { dx, dy }; });
}

void tfdDesign::SetElementMagnitude(int i, double magnitude)
{
  this->EditElement(
    i, "SetElementMagnitude", [&](tfd::DesignElement& e) { e.magnitude = magnitude; });
}

void tfdDesign::SetElementOrder(int i, int order)
{
  this->EditElement(i, "SetElementOrder", [&](tfd::DesignElement& e) { e.order = order; });
}

void tfdDesign::SetElementMatrix(int i, double a, double b, double c, double d)
{
  this->EditElement(
    i, "SetElementMatrix", [&](tfd::DesignElement& e) { e.matrix = { a, b, c, d }; });
}

void tfdDesign::RemoveElement(int i)
{
  if (i < 0 || i >= this->GetNumberOfElements())
  {
    this->Fail("RemoveElement: no element " + std::to_string(i));
    return;
  }
  this->Design->elements.erase(this->Design->elements.begin() + i);
  this->Modified();
}

void tfdDesign::RemoveAllElements()
{
  this->Design->elements.clear();
  this->Modified();
}

int tfdDesign::GetNumberOfElements() const
{
  return static_cast<int>(this->Design->elements.size());
}

namespace
{
const tfd::DesignElement* At(const tfd::Design& d, int i)
{
  return i >= 0 && i < static_cast<int>(d.elements.size()) ? &d.elements[i] : nullptr;
}
} // namespace

const char* tfdDesign::GetElementType(int i) const
{
  const tfd::DesignElement* e = At(*this->Design, i);
  return e ? tfd::ElementTypeName(e->type) : nullptr;
}

void tfdDesign::GetElementCenter(int i, double center[2]) const
{
  const tfd::DesignElement* e = At(*this->Design, i);
  center[0] = e ? e->center[0] : 0.0;
  center[1] = e ? e->center[1] : 0.0;
}

double tfdDesign::GetElementRotation(int i) const
{
  const tfd::DesignElement* e = At(*this->Design, i);
  return e ? e->rotation : 0.0;
}

double tfdDesign::GetElementScale(int i) const
{
  const tfd::DesignElement* e = At(*this->Design, i);
  return e ? e->scale : 0.0;
}

double tfdDesign::GetElementIndex(int i) const
{
  const tfd::DesignElement* e = At(*this->Design, i);
  return e ? tfd::ElementIndex(*e) : 0.0;
}

double tfdDesign::GetTotalIndex() const
{
  return tfd::TotalIndex(*this->Design);
}

const tfd::Design& tfdDesign::GetDesign() const
{
  return *this->Design;
}

void tfdDesign::SetDesign(const tfd::Design& design)
{
  *this->Design = design;
  this->Modified();
}

void tfdDesign::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const auto& b = this->Design->domain.bounds;
  os << indent << "Bounds: (" << b[0] << ", " << b[1] << ", " << b[2] << ", " << b[3] << ")\n";
  os << indent << "Resolution: (" << this->Design->domain.resolution[0] << ", "
     << this->Design->domain.resolution[1] << ")\n";
  os << indent << "Decay: " << this->Design->decay << "\n";
  os << indent << "Combine: " << this->GetCombine() << "\n";
  os << indent << "NumberOfElements: " << this->Design->elements.size() << "\n";
  os << indent << "TotalIndex: " << this->GetTotalIndex() << "\n";
}
