#include "viz/render/render_surfaces.hpp"

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkIdList.h>
#include <vtkNew.h>

#include <cmath>
#include <map>
#include <utility>

#include "viz/internal/multiblock_file.hpp"

namespace imrad {

void RenderSurfaces::add(Polygon polygon, std::span<const double> vertex_values,
                         std::size_t surface) {
  if (surface_polygons.size() <= surface) surface_polygons.resize(surface + 1);
  surface_polygons[surface].push_back(polygons.size());
  surface_of.push_back(surface);
  for (const Vec3& p : polygon) {
    if (bounds.valid()) {
      bounds.min = bounds.min.cwiseMin(p);
      bounds.max = bounds.max.cwiseMax(p);
    } else {
      bounds = {p, p};
    }
  }
  normals.push_back(polygon_normal(polygon));
  polygons.push_back(std::move(polygon));
  values.insert(values.end(), vertex_values.begin(), vertex_values.end());
  offsets.push_back(values.size());
}

RenderInput load_render_input(const std::filesystem::path& vtm_path,
                              const std::optional<std::string>& array) {
  const viz::MultiblockFile file = viz::read_multiblock(vtm_path);
  RenderInput input;
  input.file = vtm_path.string();
  input.array =
      choose_color_array(file.catalog, array.value_or("L_cd_m2"), std::nullopt, input.file);
  const bool per_point = input.array.association == ArrayAssociation::point;

  vtkNew<vtkIdList> ids;
  Polygon polygon;
  std::vector<double> vertex_values;
  std::map<std::pair<std::size_t, long long>, std::size_t> surface_index;  // (block, id) → index
  for (std::size_t b = 0; b < file.blocks.size(); ++b) {
    vtkDataSet* data = file.blocks[b].data;
    vtkDataArray* values = viz::find_array(data, input.array);
    vtkDataArray* surface_ids = data->GetCellData()->GetArray("surface_id");
    for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c) {
      data->GetCellPoints(c, ids);
      polygon.clear();
      vertex_values.clear();
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
        const vtkIdType id = ids->GetId(k);
        double x[3];
        data->GetPoint(id, x);
        polygon.emplace_back(x[0], x[1], x[2]);
        if (values != nullptr) vertex_values.push_back(values->GetComponent(per_point ? id : c, 0));
      }
      if (polygon.size() < 3 || polygon_area(polygon) <= 0.0) {
        ++input.degenerate_cells;
        continue;
      }
      if (values == nullptr) ++input.cells_without_array;
      const auto id = surface_ids != nullptr ? std::llround(surface_ids->GetComponent(c, 0)) : -1LL;
      const auto [entry, added] = surface_index.try_emplace({b, id}, surface_index.size());
      input.surfaces.add(polygon, vertex_values, entry->second);
    }
  }
  return input;
}

}  // namespace imrad
