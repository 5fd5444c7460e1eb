#pragma once
// A file that cannot be written (full disk, read-only or vanished folder): the
// filesystem_error the imrad command prints as "imrad: cannot write PATH: REASON", exit 1.
#include <filesystem>
#include <system_error>

namespace imrad {

// The system's reason for the write that just failed (errno), or an I/O error if none is set.
std::error_code last_write_error();

// "cannot write" naming `path`, with `reason`.
std::filesystem::filesystem_error write_failure(const std::filesystem::path& path,
                                                std::error_code reason = last_write_error());

}  // namespace imrad
