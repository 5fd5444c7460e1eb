#include <iostream>

#include "apps/commands.hpp"
#include "io/scene/scene_loader.hpp"

namespace imrad {

int run_check(const std::string& scene_path) {
  const SceneFile file = load_scene_file(scene_path);  // throws InputError on the first problem
  std::cout << summarize_scene(file.scene, file.changes.size());
  std::cout << "ok: " << scene_path << " is valid\n";
  return 0;
}

}  // namespace imrad
