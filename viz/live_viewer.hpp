#pragma once
// `imrad view SCENE.json --live`: the viewer on a solved state that stays in memory, with
// controls for dynamic changes (docs/user/viewer.md, "Live changes"). No VTK types here.
#include <memory>

#include "solver/shooting/im_state.hpp"
#include "solver/shooting/shooting.hpp"
#include "viz/viewer.hpp"

namespace imrad {

// As run_viewer, on `state` (solved) rather than files: options.input is only the name shown;
// --step and --wireframe --layer (interaction meshes) do not apply. Further shooting uses
// `shooting`. Exit status as run_viewer's.
int run_live_viewer(const ViewOptions& options, std::unique_ptr<ImState> state,
                    const ShootingOptions& shooting);

}  // namespace imrad
