#pragma once
// A small hand-built MultiBlockResult: block "floor" is two triangles over the unit square,
// block "walls" one quad and one triangle; values are distinct so a mix-up cannot pass.
#include "solver/results.hpp"

namespace imrad::test {

inline MultiBlockResult sample_result() {
  MultiBlockResult result;
  PolygonMeshBlock floor;
  floor.name = "floor";
  floor.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  floor.cell_offsets = {0, 3, 6};
  floor.connectivity = {0, 1, 2, 0, 2, 3};
  floor.point_arrays = {{"E_total", {100.5, 200.25, 300.125, 400.0625}, false},
                        {"E_layerA", {10.5, 20.25, 30.125, 40.0625}, false}};
  floor.cell_arrays = {
      {"surface_id", {0, 1}, true}, {"depth", {3, 4}, true}, {"area_m2", {0.5, 0.5}, false}};

  PolygonMeshBlock walls;
  walls.name = "walls";
  walls.points = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 0, 2.5), Vec3(0, 0, 2.5),
                  Vec3(3, 0, 1.0 / 3.0)};
  walls.cell_offsets = {0, 4, 7};
  walls.connectivity = {0, 1, 2, 3, 1, 4, 2};
  walls.point_arrays = {{"E_total", {1.0 / 3.0, 2e-7, 3e5, 4.5, 0.0}, false},
                        {"E_layerA", {0.1, 0.2, 0.3, 0.4, 0.5}, false}};
  walls.cell_arrays = {
      {"surface_id", {7, 8}, true}, {"depth", {0, 12}, true}, {"area_m2", {5.0, 1.25}, false}};

  result.blocks = {floor, walls};
  result.field_data.units = "lux";
  result.field_data.scene = "office & co";
  result.field_data.iteration = 42;
  result.field_data.convergence_ratio = 0.0123456789;
  result.field_data.layer_names = {"floor", "walls", "layerA"};
  return result;
}

}  // namespace imrad::test
