#pragma once
// Reads a ParaView time series (.pvd, a VTK "Collection"): VTK 9.1 has no reader for it.
#include <filesystem>
#include <vector>

#include "io/output/pvd_writer.hpp"

namespace imrad {

// The steps in file order, each file as written (relative to the .pvd). Throws InputError
// naming the file when it is missing, not XML, or not a Collection.
std::vector<PvdStep> read_pvd(const std::filesystem::path& pvd_path);

}  // namespace imrad
