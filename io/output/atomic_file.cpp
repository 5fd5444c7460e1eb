#include "io/output/atomic_file.hpp"

#include <cerrno>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "io/output/interrupt_cleanup.hpp"
#include "io/output/temp_name.hpp"
#include "io/output/write_failure.hpp"

namespace imrad {

void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path& temp_path)>& write) {
  if (target.filename().empty()) {
    throw std::invalid_argument("write_atomically: '" + target.string() + "' names no file");
  }
  create_parent_directories(target);
  const std::filesystem::path temp = temporary_sibling(target, "tmp");
  const TemporaryInFlight in_flight(temp);
  try {
    write(temp);
    std::filesystem::rename(temp, target);
  } catch (const std::filesystem::filesystem_error& e) {
    std::error_code ignored;  // the original error matters, not a failed clean-up
    std::filesystem::remove_all(temp, ignored);
    throw write_failure(target, e.code());  // the file the user asked for, not its temporary
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove_all(temp, ignored);
    throw;
  }
}

void write_text_atomically(const std::filesystem::path& target, const std::string& text) {
  write_atomically(target, [&](const std::filesystem::path& temp) {
    errno = 0;
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw write_failure(temp);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) throw write_failure(temp);
  });
}

}  // namespace imrad
