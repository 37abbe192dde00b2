#include "FileHead.h"

#include <fstream>

namespace tfd
{

bool FileHeadContains(const std::string& path, const std::string& text, std::size_t bytes)
{
  std::ifstream in(path, std::ios::binary);
  std::string head(bytes, '\0');
  in.read(&head[0], static_cast<std::streamsize>(bytes));
  head.resize(in.gcount() > 0 ? static_cast<std::size_t>(in.gcount()) : 0);
  return head.find(text) != std::string::npos;
}

} // namespace tfd
