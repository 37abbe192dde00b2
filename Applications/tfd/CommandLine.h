// CommandLine: the small argument parser of the tfd command. Options are declared with their
// help text, so `--help` always lists exactly what a command accepts.
#ifndef tfd_CommandLine_h
#define tfd_CommandLine_h

#include <map>
#include <string>
#include <vector>

namespace tfdcli
{

/// A usage error: the command prints it with a hint to --help and exits with status 2.
struct UsageError
{
  std::string message;
};

class CommandLine
{
public:
  CommandLine(std::string command, std::string synopsis, std::string description);

  /// An option taking `arity` values (0 for a flag), e.g. Option("-o", "--output", 1, "DIR", ..).
  void Option(const std::string& shortName, const std::string& longName, int arity,
    const std::string& metavar, const std::string& help);
  /// A positional argument, in order.
  void Positional(const std::string& name, const std::string& help, bool required = true);

  /// Parses argv; throws UsageError. Returns false when --help was asked for (help is printed).
  bool Parse(const std::vector<std::string>& args);

  bool Has(const std::string& longName) const;
  /// Throws UsageError ("missing -o FIELD", from the option's own names) unless it was given.
  void Require(const std::string& longName) const;
  /// The option's values; empty if not given.
  const std::vector<std::string>& Values(const std::string& longName) const;
  std::string Value(const std::string& longName, const std::string& fallback = "") const;
  std::string PositionalValue(std::size_t k) const;
  std::size_t PositionalCount() const { return this->Positionals.size(); }

  /// Numeric values with range checks; throw UsageError naming the option.
  int IntValue(const std::string& longName, std::size_t k, int lo, int hi) const;
  double DoubleValue(const std::string& longName, std::size_t k) const;

  std::string Help() const;

private:
  struct Spec
  {
    std::string shortName, longName, metavar, help;
    int arity = 0;
  };
  struct PositionalSpec
  {
    std::string name, help;
    bool required = true;
  };
  std::string Command, Synopsis, Description;
  std::vector<Spec> Specs;
  std::vector<PositionalSpec> PositionalSpecs;
  std::map<std::string, std::vector<std::string>> Given;
  std::vector<std::string> Positionals;
};

} // namespace tfdcli

#endif
