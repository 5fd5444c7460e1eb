#pragma once
// One dynamic change given outside the scene file (`imrad change --op JSON`), parsed and
// validated exactly as an entry of the scene's "changes" list (SPEC.md §2): names are checked
// against the scene as it stands after the changes applied before it.
#include <filesystem>
#include <string>
#include <vector>

#include "solver/dynamic/change.hpp"
#include "solver/scene/scene.hpp"

namespace imrad {

// `json_text` is one change object; messages start with `source_name` ("--op: /value: ...").
// `earlier` holds the JSON of the changes already applied, in order (their effects on names
// and on the sky are replayed; their files are not read again). Relative paths resolve
// against `base_dir` (the scene file's folder, as for the scene's own changes). Throws
// InputError.
Change parse_change(const std::string& json_text, const std::string& source_name,
                    const Scene& scene, const std::vector<std::string>& earlier,
                    const std::filesystem::path& base_dir);

}  // namespace imrad
