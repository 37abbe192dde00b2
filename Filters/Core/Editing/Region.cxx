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

std::vector<std::array<double, 2>> ParsePolygon(const std::string& text)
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
      throw Error("expected {\"polygon\": [[x, y], ...]} or an array of [x, y] points");
    }
    j = j["polygon"];
    where = "polygon";
  }
  if (!j.is_array() || j.size() < 3)
  {
    throw Error((where.empty() ? std::string("polygon") : where) +
      ": expected an array of at least 3 [x, y] points");
  }
  std::vector<std::array<double, 2>> polygon;
  for (std::size_t k = 0; k < j.size(); ++k)
  {
    const auto& p = j[k];
    const std::string at = where + "[" + std::to_string(k) + "]";
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
    {
      throw Error(at + ": expected [x, y]");
    }
    const double x = p[0].get<double>(), y = p[1].get<double>();
    if (!std::isfinite(x) || !std::isfinite(y))
    {
      throw Error(at + ": expected finite coordinates");
    }
    polygon.push_back({ x, y });
  }
  return polygon;
}

std::vector<std::array<double, 2>> LoadPolygon(const std::string& path)
{
  const std::string text = ReadFile(path);
  try
  {
    return ParsePolygon(text);
  }
  catch (const Error& e)
  {
    throw Error(path + ": " + e.what());
  }
}

} // namespace tfd
