#include "io/output/write_failure.hpp"

#include <cerrno>

namespace imrad {

std::error_code last_write_error() {
  const int code = errno;
  return code != 0 ? std::error_code(code, std::generic_category())
                   : std::make_error_code(std::errc::io_error);
}

std::filesystem::filesystem_error write_failure(const std::filesystem::path& path,
                                                std::error_code reason) {
  return std::filesystem::filesystem_error("cannot write", path, reason);
}

}  // namespace imrad
