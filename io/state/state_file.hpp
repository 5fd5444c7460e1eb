#pragma once
// A solved state saved to a file and loaded back (`imrad solve --save-state`, `imrad change`):
// binary, versioned, little-endian (docs/maintainer/dynamic.md). Loading reads the scene again from
// the path the state names, checks it is the scene the state was solved for, rebuilds what
// follows from the scene (receivers, BVH, portals) and restores everything the solve and the
// changes so far modified, bit for bit: a change applied to a loaded state gives what it gives
// applied straight after the solve.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "solver/scene/scene.hpp"
#include "solver/shooting/shooting.hpp"

namespace imrad {

inline constexpr std::uint32_t kStateFormatVersion =
    9;  // 2: surfaces added by changes; 3: delta shots per change; 4: shaft re-shoots option; 5:
        // sky views; 6: with blocked pieces; 7: layers' mesh scale; 8: the energy ledger;
        // 9: discontinuity meshing

// `changes` holds the JSON text of the changes applied so far, in order (Change::raw_json):
// a later change is validated against the scene as they left it. `options` gives the shooting
// options propagation uses (multigrid and its schedule; callbacks are not saved). The state's
// scene must have been loaded from a file (its source_path). Writes atomically.
void save_state(const std::filesystem::path& path, const ImState& state,
                const ShootingOptions& options, const std::vector<std::string>& changes);

struct LoadedState {
  std::unique_ptr<Scene> scene;  // declared first: the state refers to it
  std::unique_ptr<ImState> state;
  ShootingOptions options;           // as saved, without callbacks
  std::vector<std::string> changes;  // as saved
  std::uint64_t file_bytes = 0;
};

// Throws InputError (one line, naming `path`): not a state file, a format version this build
// does not read, a scene that changed since the state was saved (naming what differs), a
// truncated or corrupt file. `threads` overrides the saved solver.threads.
LoadedState load_state(const std::filesystem::path& path,
                       std::optional<int> threads = std::nullopt);

}  // namespace imrad
