#pragma once
// What the solver hands to writers and the viewer: plain polygon meshes with named arrays,
// grouped in blocks (one per layer). Writers turn these into VTK files without knowing the
// solver's internals; the solver never knows about VTK.
#include <string>
#include <vector>

#include "solver/geometry/vec.hpp"

namespace imrad {

struct NamedArray {
  std::string name;
  std::vector<double> values;  // one per point (point data) or per cell (cell data)
  bool integer = false;        // write as an integer array (ids, depths, counts)
};

// One unstructured grid of convex polygons (VTK_POLYGON cells).
struct PolygonMeshBlock {
  std::string name;
  std::vector<Vec3> points;
  std::vector<int> cell_offsets;  // cell c uses connectivity[cell_offsets[c] .. cell_offsets[c+1])
  std::vector<int> connectivity;  // indices into points
  std::vector<NamedArray> point_arrays;
  std::vector<NamedArray> cell_arrays;

  std::size_t cell_count() const { return cell_offsets.empty() ? 0 : cell_offsets.size() - 1; }
};

// Field data shared by the whole multiblock (SPEC.md §4).
struct ResultFieldData {
  std::string units = "lux";
  std::string scene;
  int iteration = 0;
  double convergence_ratio = 0.0;
  std::vector<std::string> layer_names;
};

struct MultiBlockResult {
  std::vector<PolygonMeshBlock> blocks;
  ResultFieldData field_data;
};

}  // namespace imrad
