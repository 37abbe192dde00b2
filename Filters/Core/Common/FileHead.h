// FileHead: what a reader looks at to tell its files from other documents of the same extension.
#ifndef tfd_FileHead_h
#define tfd_FileHead_h

#include <cstddef>
#include <string>

namespace tfd
{

/// Whether the file's first `bytes` bytes hold `text` (false for a file that cannot be read).
bool FileHeadContains(const std::string& path, const std::string& text, std::size_t bytes = 4096);

} // namespace tfd

#endif
