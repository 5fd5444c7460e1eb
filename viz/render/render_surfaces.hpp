#pragma once
// What `imrad render` casts rays at: every cell of a result .vtm as one convex polygon, with the
// chosen array's values at its vertices. No VTK types here.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "solver/geometry/polygon.hpp"
#include "viz/base/array_choice.hpp"
#include "viz/base/camera_preset.hpp"

namespace imrad {

struct RenderSurfaces {
  std::vector<Polygon> polygons;  // non-degenerate cells of every block, in file order
  std::vector<Vec3> normals;      // unit front normals (Newell, the cells' winding)
  // Polygon p's values at its vertices are values[offsets[p] .. offsets[p+1]); an empty range
  // means its block lacks the array.
  std::vector<std::size_t> offsets{0};
  std::vector<double> values;
  // The input surface each polygon is a cell of (its block and `surface_id`; the block alone
  // when the file has no surface_id), and the polygons of each: a ray's hit point is looked
  // up among its surface's cells when it falls outside the cell Embree reported (grazing rays
  // and the caster's lift, luminance_image.cpp).
  std::vector<std::size_t> surface_of;
  std::vector<std::vector<std::size_t>> surface_polygons;
  Bounds3 bounds{Vec3::Constant(1.0), Vec3::Constant(-1.0)};  // invalid while empty

  // Appends one polygon of surface `surface` (an index into surface_polygons, grown as
  // needed); vertex_values empty when it has no array.
  void add(Polygon polygon, std::span<const double> vertex_values, std::size_t surface = 0);
  std::size_t size() const { return polygons.size(); }
  bool has_values(std::size_t p) const { return offsets[p + 1] > offsets[p]; }
  std::span<const double> values_of(std::size_t p) const {
    return {values.data() + offsets[p], offsets[p + 1] - offsets[p]};
  }
};

struct RenderInput {
  std::string file;  // the .vtm read
  ColorArray array;  // what the pixels hold
  RenderSurfaces surfaces;
  std::size_t cells_without_array = 0;  // cells of blocks that lack the array
  std::size_t degenerate_cells = 0;     // left out: fewer than 3 points or no area
};

// Reads the multiblock and takes `array` (default L_cd_m2) from it: a point array is
// interpolated at the hit, a cell array is constant over each cell. Throws InputError naming
// the file and what it holds when the array is unknown or the file unreadable.
RenderInput load_render_input(const std::filesystem::path& vtm_path,
                              const std::optional<std::string>& array);

}  // namespace imrad
