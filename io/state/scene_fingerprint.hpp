#pragma once
// io-private: what a state file remembers of its scene to tell whether the scene it loads is
// the one the state was solved for. Hashes of the loaded Scene model, item by item (not of the
// files' bytes): every file the scene names (OBJ, MTL, IES, LDT) enters through what it
// defines, edits that cannot change the solution (formatting, grids, the changes list, the
// solver block, whose effective values the state keeps) do not count, and a mismatch names
// the surface, material or luminaire that differs.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/state/state_codec.hpp"
#include "solver/scene/scene.hpp"

namespace imrad::state_io {

struct SceneFingerprint {
  std::uint64_t spectrum = 0, layers = 0, sky = 0;
  std::vector<std::uint64_t> materials, surfaces, luminaires;
};

SceneFingerprint fingerprint(const Scene& scene);
void write_fingerprint(StateWriter& out, const SceneFingerprint& f);
SceneFingerprint read_fingerprint(StateReader& in);

// What differs between the scene as saved and as loaded now ("surface room.obj:12 (its
// geometry, layer or material)"), or nullopt when they are the same.
std::optional<std::string> describe_difference(const SceneFingerprint& saved,
                                               const SceneFingerprint& now, const Scene& scene);

}  // namespace imrad::state_io
