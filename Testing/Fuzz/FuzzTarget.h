// FuzzTarget: what every fuzz target shares. A target feeds one input to what TFD does with a
// file of its kind; a tfd::Error is the documented, correct rejection of bad input, and anything
// else (another exception, a failed check, a crash, a sanitizer report, a hang) is a bug. Bugs
// abort, so libFuzzer keeps the input and the replay test fails (docs/internals/fuzzing.md).
#ifndef tfd_FuzzTarget_h
#define tfd_FuzzTarget_h

#include "Error.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace tfd
{
namespace fuzz
{

/// Reports a finding and aborts: libFuzzer then writes the input out as a crash.
[[noreturn]] inline void Bug(const std::string& what)
{
  std::fprintf(stderr, "tfd fuzz: BUG: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void Check(bool ok, const char* what)
{
  if (!ok)
  {
    Bug(what);
  }
}

/// Runs one input: a tfd::Error thrown by `step` rejects the input, as TFD documents; any other
/// exception is a bug.
template <typename Step>
void Run(Step step)
{
  try
  {
    step();
  }
  catch (const Error&)
  {
  }
  catch (const std::exception& e)
  {
    Bug(std::string("an exception other than tfd::Error: ") + e.what());
  }
  catch (...)
  {
    Bug("an exception that is not a std::exception");
  }
}

/// A step on input TFD has already accepted (writing a parsed design back, say): there a
/// tfd::Error is a bug too, since the input should have been rejected where it was read.
template <typename Step>
auto Accepted(const char* what, Step step) -> decltype(step())
{
  try
  {
    return step();
  }
  catch (const std::exception& e)
  {
    Bug(std::string(what) + " threw on accepted input: " + e.what());
  }
}

} // namespace fuzz
} // namespace tfd

#endif
