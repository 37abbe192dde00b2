#include "RegionBoundaries.h"

#include <algorithm>

namespace tfd
{

bool AcrossRegions(const TriangleMesh& mesh, const int* labels, TriangleMesh::Id t)
{
  const std::array<TriangleMesh::Id, 3> c = mesh.Triangle(t);
  return labels[c[0]] != labels[c[1]] || labels[c[1]] != labels[c[2]];
}

std::size_t DropAcrossRegions(const TriangleMesh& mesh, const int* labels,
  std::vector<FirstOrderZero>& zeros, std::vector<TriangleMesh::Id>& zeroTriangles)
{
  const std::size_t before = zeros.size();
  zeros.erase(std::remove_if(zeros.begin(), zeros.end(),
                [&](const FirstOrderZero& z) { return AcrossRegions(mesh, labels, z.triangle); }),
    zeros.end());
  zeroTriangles.erase(std::remove_if(zeroTriangles.begin(), zeroTriangles.end(),
                        [&](TriangleMesh::Id t) { return AcrossRegions(mesh, labels, t); }),
    zeroTriangles.end());
  return before - zeros.size();
}

} // namespace tfd
