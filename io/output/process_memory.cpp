#include "io/output/process_memory.hpp"

#include <malloc.h>

#include <fstream>
#include <sstream>
#include <string>

namespace imrad {

namespace {

// Linux proc(5): "VmHWM:    123456 kB" (the high-water mark), "VmRSS: ..." (now).
std::uint64_t status_kib_field(const std::string& key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(key, 0) != 0) continue;
    std::istringstream fields(line.substr(key.size()));
    std::uint64_t kib = 0;
    std::string unit;
    if (!(fields >> kib >> unit) || unit != "kB") return 0;
    return kib * 1024;
  }
  return 0;
}

}  // namespace

std::uint64_t peak_rss_bytes() {
  return status_kib_field("VmHWM:");
}

std::uint64_t current_rss_bytes() {
  return status_kib_field("VmRSS:");
}

bool reset_peak_rss() {
  malloc_trim(0);
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  return static_cast<bool>(clear);
}

}  // namespace imrad
