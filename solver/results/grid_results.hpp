#pragma once
// Calculation grids (SPEC.md §2 grids): a lux meter at each point of an nu × nv grid, fed by
// the converged solution through probe().
#include <string>
#include <vector>

#include "solver/results.hpp"
#include "solver/results/results_builder.hpp"

namespace imrad {

struct GridResult {
  std::string name;
  int nu = 1, nv = 1;
  std::vector<ProbePoint> points;  // u fastest
  ProbeResult values;
};

// Point (i, j) = origin + s·u + t·v, s = i/(nu−1), t = j/(nv−1); a count of 1 is the middle.
std::vector<ProbePoint> grid_points(const GridSpec& grid);

std::vector<GridResult> evaluate_grids(const ImState& state);

// grids.vtm: one block per grid, a quad mesh over its points with E_total and E_<layer>.
MultiBlockResult grid_multiblock(const ImState& state, const std::vector<GridResult>& grids);

}  // namespace imrad
