#include "viz/viewer.hpp"

#include <iostream>
#include <stdexcept>
#include <vector>

#include "io/input_error.hpp"
#include "viz/base/array_choice.hpp"
#include "viz/base/colour_map.hpp"
#include "viz/base/view_source.hpp"
#include "viz/internal/display_check.hpp"
#include "viz/internal/multiblock_file.hpp"
#include "viz/internal/screenshot.hpp"
#include "viz/internal/view_scene.hpp"
#include "viz/internal/viewer_window.hpp"

namespace imrad {
namespace {

// The mesh the lines outline: the interaction mesh of --layer when there is one, else the
// result's own cells (the union of every IM of each surface).
std::vector<vtkDataSet*> wire_meshes(const ViewOptions& options, const ViewSource& source,
                                     const viz::MultiblockFile& result,
                                     std::optional<viz::MultiblockFile>& interaction,
                                     std::string& what) {
  std::vector<vtkDataSet*> meshes;
  if (options.layer) {
    if (source.interaction_vtm.empty()) {
      if (options.wireframe) {
        throw InputError("--wireframe --layer " + *options.layer +
                         ": no interaction_meshes.vtm beside " + source.result_vtm.string());
      }
    } else {
      interaction = viz::read_multiblock(source.interaction_vtm);
      const viz::Block* block = interaction->find_block(*options.layer);
      if (block == nullptr && options.wireframe) {
        std::vector<std::string> names;
        for (const viz::Block& b : interaction->blocks) names.push_back(b.name);
        throw InputError("--wireframe --layer " + *options.layer + ": " +
                         source.interaction_vtm.string() + " has no block for that layer " +
                         "(emitting layers: " + join_names(names) + ")");
      }
      if (block != nullptr) {
        what = "interaction mesh of " + *options.layer + " (" +
               std::to_string(block->data->GetNumberOfCells()) + " patches)";
        return {block->data.GetPointer()};
      }
    }
  }
  vtkIdType cells = 0;
  for (const viz::Block& block : result.blocks) {
    meshes.push_back(block.data);
    cells += block.data->GetNumberOfCells();
  }
  what = "result cells (" + std::to_string(cells) + " patches)";
  return meshes;
}

}  // namespace

int run_viewer(const ViewOptions& options) {
  if (options.width < 16 || options.height < 16 || options.width > 16384 ||
      options.height > 16384) {
    throw InputError("--size " + std::to_string(options.width) + "x" +
                     std::to_string(options.height) + ": expected 16..16384 pixels each way");
  }
  const ViewSource source = resolve_view_source(options.input, options.step);
  const viz::MultiblockFile result = viz::read_multiblock(source.result_vtm);
  const std::string file = source.result_vtm.string();
  viz::SceneSettings settings;
  settings.color = choose_color_array(result.catalog, options.array, options.layer, file);
  settings.log_scale = options.log_scale.value_or(log_scale_suits(result.stats(settings.color)));
  settings.wireframe = options.wireframe;

  std::optional<viz::MultiblockFile> interaction;
  std::string lines_what;
  const std::vector<vtkDataSet*> meshes =
      wire_meshes(options, source, result, interaction, lines_what);

  // Only now, with the input known to be good, look for something to render on.
  if (const std::optional<std::string> problem = viz::rendering_unavailable()) {
    std::cerr << *problem << "\n";
    return 1;
  }

  viz::ViewScene scene(result, meshes, settings);
  std::cout << "imrad view: " << file
            << (source.step >= 0 ? " (step " + std::to_string(source.step) + ")" : "") << ": "
            << scene.describe_color();
  if (options.wireframe) std::cout << "; lines: " << lines_what;
  std::cout << std::endl;  // flushed: the window may run for long

  if (options.screenshot) {
    return viz::write_screenshot_and_report(scene, options.camera, options.width, options.height,
                                            *options.screenshot);
  }

  viz::WindowSetup setup;
  setup.camera = options.camera;
  setup.width = options.width;
  setup.height = options.height;
  setup.arrays = colorable_arrays(result.catalog);
  setup.title = source.result_vtm.filename().string();
  viz::run_window(scene, setup);
  return 0;
}

std::optional<std::string> viewer_unavailable() {
  return viz::rendering_unavailable();
}

}  // namespace imrad
