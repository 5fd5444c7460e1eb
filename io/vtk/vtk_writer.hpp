#pragma once
// MultiBlockResult → a VTK XML multiblock (.vtm) and its .vtu pieces, readable by ParaView.
// Pieces go to "<stem>/<index>_<block>.vtu" beside the .vtm; every file is written atomically.
#include <filesystem>

#include "solver/results.hpp"

namespace imrad {

void write_vtm(const MultiBlockResult& result, const std::filesystem::path& vtm_path);

}  // namespace imrad
