#pragma once
// A tiny result folder with known values, for the viewer tests.
#include <filesystem>

#include "io/vtk/vtk_writer.hpp"
#include "solver/results.hpp"

namespace imrad::viz_test {

// A unit floor facing up (+z) and a unit ceiling at z = 1 facing down, with layer arrays of
// known values: E_a is 100 on the floor and 300 on the ceiling, so with E_a's scale [100, 300]
// the floor is all blue and the ceiling all red; E_b ramps 0 → 1000 across the floor.
inline void write_two_sided_box(const std::filesystem::path& dir) {
  MultiBlockResult result;
  PolygonMeshBlock floor;
  floor.name = "floor";
  floor.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  floor.cell_offsets = {0, 4};
  floor.connectivity = {0, 1, 2, 3};  // counter-clockwise seen from above
  floor.point_arrays = {{"E_total", {100, 100, 1100, 1100}, false},
                        {"E_a", {100, 100, 100, 100}, false},
                        {"E_b", {0, 0, 1000, 1000}, false}};
  floor.cell_arrays = {{"depth", {3}, true}};
  PolygonMeshBlock ceiling = floor;
  ceiling.name = "ceiling";
  ceiling.points = {Vec3(0, 0, 1), Vec3(0, 1, 1), Vec3(1, 1, 1), Vec3(1, 0, 1)};  // faces down
  ceiling.point_arrays = {{"E_total", {300, 300, 300, 300}, false},
                          {"E_a", {300, 300, 300, 300}, false},
                          {"E_b", {0, 0, 0, 0}, false}};
  result.blocks = {floor, ceiling};
  result.field_data.scene = "box";
  result.field_data.layer_names = {"floor", "ceiling", "a", "b"};
  write_vtm(result, dir / "result.vtm");
}

}  // namespace imrad::viz_test
