#include "OffFile.h"

#include "AtomicFile.h"
#include "Error.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace tfd
{

namespace
{
// The OFF text as whitespace-separated tokens, with the line each comes from.
class Tokens
{
public:
  Tokens(const std::string& text, const std::string& name)
    : Text(text)
    , Name(name)
  {
  }

  bool Next(std::string& token)
  {
    while (this->At < this->Text.size())
    {
      const char c = this->Text[this->At];
      if (c == '#')
      {
        while (this->At < this->Text.size() && this->Text[this->At] != '\n')
        {
          ++this->At;
        }
      }
      else if (c == '\n')
      {
        ++this->Line;
        ++this->At;
      }
      else if (c == ' ' || c == '\t' || c == '\r')
      {
        ++this->At;
      }
      else
      {
        const std::size_t begin = this->At;
        while (this->At < this->Text.size() && !std::isspace(static_cast<unsigned char>(this->Text[this->At])) &&
          this->Text[this->At] != '#')
        {
          ++this->At;
        }
        token.assign(this->Text, begin, this->At - begin);
        this->TokenLine = this->Line;
        return true;
      }
    }
    return false;
  }

  // The rest of the current line (colours after a face's ids), skipped.
  void SkipLine()
  {
    while (this->At < this->Text.size() && this->Text[this->At] != '\n')
    {
      ++this->At;
    }
  }

  [[noreturn]] void Fail(const std::string& what) const
  {
    throw Error(this->Name + ", line " + std::to_string(this->TokenLine) + ": " + what);
  }

  double Number(const char* what)
  {
    std::string token;
    if (!this->Next(token))
    {
      this->TokenLine = this->Line;
      this->Fail(std::string("the file ends where ") + what + " was expected");
    }
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0' || errno == ERANGE)
    {
      this->Fail(std::string("expected ") + what + ", got \"" + token + "\"");
    }
    return value;
  }

  std::int64_t Count(const char* what, std::int64_t limit)
  {
    const double value = this->Number(what);
    if (!(value >= 0.0 && value <= static_cast<double>(limit)) || value != static_cast<double>(static_cast<std::int64_t>(value)))
    {
      this->Fail(std::string(what) + " must be a whole number from 0 to " + std::to_string(limit));
    }
    return static_cast<std::int64_t>(value);
  }

private:
  const std::string& Text;
  const std::string& Name;
  std::size_t At = 0;
  int Line = 1;
  int TokenLine = 1;
};
} // namespace

TriangleSoup ParseOff(const std::string& text, const std::string& name)
{
  Tokens tokens(text, name);
  std::string header;
  if (!tokens.Next(header))
  {
    throw Error(name + " is empty");
  }
  const bool hasHeader = header.size() >= 3 && header.compare(header.size() - 3, 3, "OFF") == 0;
  if (hasHeader && header != "OFF" && header != "COFF" && header != "NOFF" && header != "CNOFF")
  {
    tokens.Fail("\"" + header + "\" is not an OFF header TFD reads (OFF, COFF, NOFF or CNOFF)");
  }
  const bool normals = header == "NOFF" || header == "CNOFF";
  const bool colours = header == "COFF" || header == "CNOFF";
  // A file without the header starts with the counts: put the first token back.
  std::int64_t vertices = 0;
  if (hasHeader)
  {
    vertices = tokens.Count("the number of vertices", std::int64_t(1) << 31);
  }
  else
  {
    char* end = nullptr;
    const double value = std::strtod(header.c_str(), &end);
    if (end == header.c_str() || *end != '\0' || !(value >= 0.0 && value < 2147483648.0) ||
      value != static_cast<double>(static_cast<std::int64_t>(value)))
    {
      tokens.Fail("expected the header OFF, got \"" + header + "\"");
    }
    vertices = static_cast<std::int64_t>(value);
  }
  const std::int64_t faces = tokens.Count("the number of faces", std::int64_t(1) << 31);
  tokens.Count("the number of edges", std::int64_t(1) << 40);
  // Every vertex needs at least three numbers and every face four: a file cannot promise more
  // than its size allows (no allocation on a count alone).
  if (vertices > static_cast<std::int64_t>(text.size() / 6) + 1 ||
    faces > static_cast<std::int64_t>(text.size() / 8) + 1)
  {
    tokens.Fail("the counts (" + std::to_string(vertices) + " vertices, " + std::to_string(faces) +
      " faces) are more than the file can hold");
  }
  TriangleSoup soup;
  soup.xyz.reserve(static_cast<std::size_t>(3 * vertices));
  soup.triangles.reserve(static_cast<std::size_t>(3 * faces));
  for (std::int64_t p = 0; p < vertices; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      soup.xyz.push_back(tokens.Number("a vertex coordinate"));
    }
    if (normals)
    {
      for (int c = 0; c < 3; ++c)
      {
        tokens.Number("a vertex normal");
      }
    }
    if (colours)
    {
      tokens.SkipLine();
    }
  }
  for (std::int64_t f = 0; f < faces; ++f)
  {
    const std::int64_t corners = tokens.Count("a face's number of corners", 1 << 20);
    if (corners != 3)
    {
      tokens.Fail("face " + std::to_string(f) + " has " + std::to_string(corners) +
        " corners; surfaces must be made of triangles");
    }
    for (int c = 0; c < 3; ++c)
    {
      const std::int64_t id = tokens.Count("a vertex id", vertices > 0 ? vertices - 1 : 0);
      if (id >= vertices)
      {
        tokens.Fail("vertex id " + std::to_string(id) + " is out of range");
      }
      soup.triangles.push_back(id);
    }
    tokens.SkipLine();
  }
  return soup;
}

std::string WriteOff(const TriangleSoup& soup)
{
  std::ostringstream out;
  out.precision(17);
  out << "OFF\n" << soup.xyz.size() / 3 << " " << soup.triangles.size() / 3 << " 0\n";
  for (std::size_t i = 0; i + 2 < soup.xyz.size(); i += 3)
  {
    out << soup.xyz[i] << " " << soup.xyz[i + 1] << " " << soup.xyz[i + 2] << "\n";
  }
  for (std::size_t i = 0; i + 2 < soup.triangles.size(); i += 3)
  {
    out << "3 " << soup.triangles[i] << " " << soup.triangles[i + 1] << " " << soup.triangles[i + 2]
        << "\n";
  }
  return out.str();
}

void SaveOffFile(const TriangleSoup& soup, const std::string& path)
{
  WriteFileAtomically(path, WriteOff(soup));
}

TriangleSoup ReadOffFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw Error("cannot open " + path);
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad())
  {
    throw Error("cannot read " + path);
  }
  return ParseOff(text.str(), path);
}

} // namespace tfd
