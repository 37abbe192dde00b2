#include "AtomicFile.h"

#include "Error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace tfd
{

namespace
{
std::string SystemReason()
{
  return std::strerror(errno);
}

std::string Directory(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash + 1);
}
} // namespace

std::string TemporaryPathFor(const std::string& path)
{
  // mkstemp makes the name unique and creates the file, so two writers never share it.
  std::string pattern = path + ".tmp.XXXXXX";
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0)
  {
    throw Error("cannot create a file in " + Directory(path) + ": " + SystemReason());
  }
  // mkstemp creates the file private to its owner; give it the mode a plain open() would.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  ::close(fd);
  return pattern;
}

void CommitTemporaryFile(const std::string& temporary, const std::string& path)
{
  const int fd = ::open(temporary.c_str(), O_RDONLY);
  if (fd >= 0)
  {
    ::fsync(fd);
    ::close(fd);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    const std::string reason = SystemReason();
    std::remove(temporary.c_str());
    throw Error("cannot write " + path + ": " + reason);
  }
}

void DiscardTemporaryFile(const std::string& temporary)
{
  std::remove(temporary.c_str());
}

void WriteFileAtomically(const std::string& path, const std::string& content)
{
  const std::string temporary = TemporaryPathFor(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_TRUNC);
  bool ok = fd >= 0;
  std::string reason;
  std::size_t done = 0;
  while (ok && done < content.size())
  {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    ok = n > 0;
    done += ok ? static_cast<std::size_t>(n) : 0;
  }
  if (!ok)
  {
    reason = SystemReason();
  }
  if (fd >= 0 && ::close(fd) != 0 && ok)
  {
    ok = false;
    reason = SystemReason();
  }
  if (!ok)
  {
    DiscardTemporaryFile(temporary);
    throw Error("cannot write " + path + ": " + reason);
  }
  CommitTemporaryFile(temporary, path);
}

std::string ReadFile(const std::string& path)
{
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
  {
    throw Error("cannot read " + path + ": it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw Error("cannot open " + path + ": " + SystemReason());
  }
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad())
  {
    throw Error("cannot read " + path + ": " + SystemReason());
  }
  return s.str();
}

} // namespace tfd
