#pragma once
// Vertex values of a piecewise-constant HR solution, as classical radiosity displays it
// (Cohen & Greenberg 1985; HSA 1991 §6: Gouraud shading of the leaves' radiosities): the value
// at a leaf's vertex is the mean of the leaves of the same surface touching that vertex, each
// weighted by the angle it covers around it (its interior angle at a corner, π when the vertex
// lies on one of its edges, a T-vertex). That is the mean of the constant field over a small
// circle around the vertex, so neighbours of any size and T-vertices are handled alike.
#include <cstdint>
#include <vector>

#include "solver/geometry/polygon.hpp"

namespace imrad {

// Rows in the order (leaf 0, vertex 0), (leaf 0, vertex 1), ..., (leaf 1, vertex 0), ...:
// row r averages `leaf[k]` with `weight[k]` for k in [offsets[r], offsets[r + 1]); weights of
// a row sum to 1.
struct VertexStencils {
  std::vector<std::size_t> offsets;
  std::vector<std::int32_t> leaf;
  std::vector<double> weight;
};

// `leaves`: convex polygons tiling one planar surface with unit normal `normal`; a vertex
// within `tolerance_m` of another leaf's boundary counts as touching it.
VertexStencils vertex_stencils(const std::vector<const Polygon*>& leaves, const Vec3& normal,
                               double tolerance_m);

}  // namespace imrad
