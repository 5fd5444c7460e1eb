#include "solver/results/grid_results.hpp"

namespace imrad {

std::vector<ProbePoint> grid_points(const GridSpec& grid) {
  std::vector<ProbePoint> points;
  const Vec3 n = grid.normal.normalized();
  for (int j = 0; j < grid.nv; ++j)
    for (int i = 0; i < grid.nu; ++i) {
      const double s = grid.nu > 1 ? static_cast<double>(i) / (grid.nu - 1) : 0.5;
      const double t = grid.nv > 1 ? static_cast<double>(j) / (grid.nv - 1) : 0.5;
      points.push_back(ProbePoint{grid.origin + s * grid.u + t * grid.v, n});
    }
  return points;
}

std::vector<GridResult> evaluate_grids(const ImState& state) {
  std::vector<GridResult> out;
  for (const GridSpec& g : state.prepared().scene().grids) {
    GridResult r;
    r.name = g.name;
    r.nu = g.nu;
    r.nv = g.nv;
    r.points = grid_points(g);
    r.values = probe(state, r.points);
    out.push_back(std::move(r));
  }
  return out;
}

MultiBlockResult grid_multiblock(const ImState& state, const std::vector<GridResult>& grids) {
  MultiBlockResult result;
  result.field_data.scene = state.prepared().scene().name;
  result.field_data.iteration = state.stats().iterations;
  result.field_data.convergence_ratio = state.stats().convergence_ratio;
  for (const Layer& l : state.prepared().scene().layers)
    result.field_data.layer_names.push_back(l.name);
  for (const GridResult& g : grids) {
    PolygonMeshBlock block;
    block.name = g.name;
    for (const ProbePoint& p : g.points) block.points.push_back(p.position);
    block.cell_offsets.push_back(0);
    for (int j = 0; j + 1 < g.nv; ++j)
      for (int i = 0; i + 1 < g.nu; ++i) {
        const int a = j * g.nu + i;
        for (int v : {a, a + 1, a + 1 + g.nu, a + g.nu}) block.connectivity.push_back(v);
        block.cell_offsets.push_back(static_cast<int>(block.connectivity.size()));
      }
    NamedArray total{"E_total", g.values.total_lux, false};
    block.point_arrays.push_back(std::move(total));
    for (std::size_t k = 0; k < g.values.layer_names.size(); ++k) {
      NamedArray a{"E_" + g.values.layer_names[k], {}, false};
      for (const auto& row : g.values.lux) a.values.push_back(row[k]);
      block.point_arrays.push_back(std::move(a));
    }
    result.blocks.push_back(std::move(block));
  }
  return result;
}

}  // namespace imrad
