#include "Region.h"

#include "AtomicFile.h"
#include "Error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace tfd
{

bool InsidePolygon(const std::vector<std::array<double, 2>>& polygon, double x, double y)
{
  const std::size_t n = polygon.size();
  if (n < 3)
  {
    return false;
  }
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
  {
    const auto& a = polygon[i];
    const auto& b = polygon[j];
    // On the edge (a, b): inside.
    const double cross = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
    if (cross == 0.0 && std::min(a[0], b[0]) <= x && x <= std::max(a[0], b[0]) &&
      std::min(a[1], b[1]) <= y && y <= std::max(a[1], b[1]))
    {
      return true;
    }
    if ((a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0])
    {
      inside = !inside;
    }
  }
  return inside;
}

std::vector<TriangleMesh::Id> PointsInPolygon(
  const TriangleMesh& mesh, const std::vector<std::array<double, 2>>& polygon)
{
  std::vector<TriangleMesh::Id> ids;
  for (TriangleMesh::Id p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const auto q = mesh.Point(p);
    if (InsidePolygon(polygon, q[0], q[1]))
    {
      ids.push_back(p);
    }
  }
  return ids;
}

namespace
{
// A polygon document with points of N coordinates ("[x, y]" or "[x, y, z]", as `shape` says).
template <std::size_t N>
std::vector<std::array<double, N>> ParsePoints(const std::string& text, const std::string& shape)
{
  nlohmann::json j;
  try
  {
    j = nlohmann::json::parse(text);
  }
  catch (const nlohmann::json::exception& e)
  {
    throw Error(std::string("malformed JSON: ") + e.what());
  }
  std::string where = "";
  if (j.is_object())
  {
    if (!j.contains("polygon") || j.size() != 1)
    {
      throw Error("expected {\"polygon\": [" + shape + ", ...]} or an array of " + shape +
        " points");
    }
    j = j["polygon"];
    where = "polygon";
  }
  if (!j.is_array() || j.size() < 3)
  {
    throw Error((where.empty() ? std::string("polygon") : where) +
      ": expected an array of at least 3 " + shape + " points");
  }
  std::vector<std::array<double, N>> polygon;
  for (std::size_t k = 0; k < j.size(); ++k)
  {
    const auto& p = j[k];
    const std::string at = where + "[" + std::to_string(k) + "]";
    bool numbers = p.is_array() && p.size() == N;
    for (std::size_t c = 0; numbers && c < N; ++c)
    {
      numbers = p[c].is_number();
    }
    if (!numbers)
    {
      throw Error(at + ": expected " + shape);
    }
    std::array<double, N> q;
    for (std::size_t c = 0; c < N; ++c)
    {
      q[c] = p[c].get<double>();
      if (!std::isfinite(q[c]))
      {
        throw Error(at + ": expected finite coordinates");
      }
    }
    polygon.push_back(q);
  }
  return polygon;
}

// Read(text) on the file's contents; errors are prefixed with the file name.
template <typename Parse>
auto LoadWith(const std::string& path, Parse read)
{
  const std::string text = ReadFile(path);
  try
  {
    return read(text);
  }
  catch (const Error& e)
  {
    throw Error(path + ": " + e.what());
  }
}
} // namespace

std::vector<std::array<double, 2>> ParsePolygon(const std::string& text)
{
  return ParsePoints<2>(text, "[x, y]");
}

std::vector<std::array<double, 3>> ParseSurfacePolygon(const std::string& text)
{
  return ParsePoints<3>(text, "[x, y, z]");
}

std::vector<std::array<double, 3>> LoadSurfacePolygon(const std::string& path)
{
  return LoadWith(path, ParseSurfacePolygon);
}

std::vector<std::array<double, 2>> LoadPolygon(const std::string& path)
{
  return LoadWith(path, ParsePolygon);
}

} // namespace tfd
