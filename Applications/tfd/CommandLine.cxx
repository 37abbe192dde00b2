#include "CommandLine.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace tfdcli
{

CommandLine::CommandLine(std::string command, std::string synopsis, std::string description)
  : Command(std::move(command))
  , Synopsis(std::move(synopsis))
  , Description(std::move(description))
{
  this->Option("-h", "--help", 0, "", "show this help and exit");
}

void CommandLine::Option(const std::string& shortName, const std::string& longName, int arity,
  const std::string& metavar, const std::string& help)
{
  this->Specs.push_back({ shortName, longName, metavar, help, arity });
}

void CommandLine::Positional(const std::string& name, const std::string& help, bool required)
{
  this->PositionalSpecs.push_back({ name, help, required });
}

bool CommandLine::Parse(const std::vector<std::string>& args)
{
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    if (a.size() > 1 && a[0] == '-' && !(std::isdigit(static_cast<unsigned char>(a[1])) ||
                                          a[1] == '.'))
    {
      const Spec* spec = nullptr;
      for (const Spec& s : this->Specs)
      {
        if (a == s.longName || (!s.shortName.empty() && a == s.shortName))
        {
          spec = &s;
        }
      }
      if (!spec)
      {
        throw UsageError{ "unknown option " + a };
      }
      if (spec->longName == "--help")
      {
        std::cout << this->Help();
        return false;
      }
      if (spec->arity > 0 && i + spec->arity >= args.size())
      {
        throw UsageError{ spec->longName + " needs " + std::to_string(spec->arity) + " value" +
          (spec->arity > 1 ? "s" : "") + (spec->metavar.empty() ? "" : " (" + spec->metavar + ")") };
      }
      std::vector<std::string>& values = this->Given[spec->longName];
      values.clear();
      for (int k = 0; k < spec->arity; ++k)
      {
        values.push_back(args[++i]);
      }
    }
    else
    {
      this->Positionals.push_back(a);
    }
  }
  std::size_t required = 0;
  for (const PositionalSpec& p : this->PositionalSpecs)
  {
    required += p.required ? 1 : 0;
  }
  if (this->Positionals.size() < required)
  {
    throw UsageError{ "missing " + this->PositionalSpecs[this->Positionals.size()].name };
  }
  if (this->Positionals.size() > this->PositionalSpecs.size())
  {
    throw UsageError{ "unexpected argument " + this->Positionals[this->PositionalSpecs.size()] };
  }
  return true;
}

bool CommandLine::Has(const std::string& longName) const
{
  return this->Given.count(longName) > 0;
}

void CommandLine::Require(const std::string& longName) const
{
  if (this->Has(longName))
  {
    return;
  }
  for (const Spec& spec : this->Specs)
  {
    if (spec.longName == longName)
    {
      throw UsageError{ "missing " + (spec.shortName.empty() ? spec.longName : spec.shortName) +
        (spec.metavar.empty() ? "" : " " + spec.metavar) };
    }
  }
  throw UsageError{ "missing " + longName };
}

const std::vector<std::string>& CommandLine::Values(const std::string& longName) const
{
  static const std::vector<std::string> none;
  auto it = this->Given.find(longName);
  return it == this->Given.end() ? none : it->second;
}

std::string CommandLine::Value(const std::string& longName, const std::string& fallback) const
{
  const auto& v = this->Values(longName);
  return v.empty() ? fallback : v.front();
}

std::string CommandLine::PositionalValue(std::size_t k) const
{
  return k < this->Positionals.size() ? this->Positionals[k] : std::string();
}

int CommandLine::IntValue(const std::string& longName, std::size_t k, int lo, int hi) const
{
  const std::string& text = this->Values(longName).at(k);
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi)
  {
    throw UsageError{ longName + ": expected an integer from " + std::to_string(lo) + " to " +
      std::to_string(hi) + ", got '" + text + "'" };
  }
  return static_cast<int>(v);
}

double CommandLine::DoubleValue(const std::string& longName, std::size_t k) const
{
  const std::string& text = this->Values(longName).at(k);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
  {
    throw UsageError{ longName + ": expected a finite number, got '" + text + "'" };
  }
  return v;
}

std::string CommandLine::Help() const
{
  std::ostringstream s;
  s << "usage: " << this->Synopsis << "\n\n" << this->Description << "\n";
  if (!this->PositionalSpecs.empty())
  {
    s << "\narguments:\n";
    for (const PositionalSpec& p : this->PositionalSpecs)
    {
      s << "  " << p.name << "\n      " << p.help << "\n";
    }
  }
  s << "\noptions:\n";
  for (const Spec& o : this->Specs)
  {
    s << "  " << (o.shortName.empty() ? "" : o.shortName + ", ") << o.longName
      << (o.metavar.empty() ? "" : " " + o.metavar) << "\n      " << o.help << "\n";
  }
  return s.str();
}

} // namespace tfdcli
