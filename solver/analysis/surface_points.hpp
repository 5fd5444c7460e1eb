#pragma once
// Points on the receivers for measuring a solution against the reference (imrad bench): a
// regular lattice on every active receiving surface, as a user would probe a result in
// ParaView, kept off the edges where neighbouring surfaces meet.
#include <vector>

#include "solver/prepared/prepared_scene.hpp"
#include "solver/results/results_builder.hpp"

namespace imrad {

struct SurfacePoint {
  ProbePoint probe;  // on the surface, its normal
  int surface_id = -1;
};

// About `target_count` points in all, spread in proportion to area (at least one per surface
// piece), each at least 5% of the spacing inside its piece; none on a face pressed against
// another (same plane, facing it: no light reaches it).
std::vector<SurfacePoint> surface_points(const PreparedScene& prepared, int target_count);

// The value of point array `array` of `result` at each point, interpolated linearly (fan of
// triangles from the cell's first vertex) on the cell of the point's surface that contains
// it; a cell array of that name when no point array has it. NaN where no cell contains it.
std::vector<double> result_values_at(const MultiBlockResult& result,
                                     const std::vector<SurfacePoint>& points,
                                     const std::string& array);

}  // namespace imrad
