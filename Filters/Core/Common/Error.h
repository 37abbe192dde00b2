// Error: the one exception type tfd's core throws; its message is meant for the user as is.
#ifndef tfd_Error_h
#define tfd_Error_h

#include <stdexcept>
#include <string>

namespace tfd
{

class Error : public std::runtime_error
{
public:
  explicit Error(const std::string& what)
    : std::runtime_error(what)
  {
  }
};

} // namespace tfd

#endif
