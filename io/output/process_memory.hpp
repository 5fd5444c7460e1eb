#pragma once
// Memory used by this process, for stats.json.
#include <cstdint>

namespace imrad {

// Peak resident set size (VmHWM of /proc/self/status) in bytes; 0 where it is not available.
std::uint64_t peak_rss_bytes();

// Resident set size now (VmRSS) in bytes; 0 where it is not available.
std::uint64_t current_rss_bytes();

// Resets the peak to the current resident set (proc(5): "5" to /proc/self/clear_refs, Linux
// 4.0+) after handing freed heap back to the system, so the next peak_rss_bytes() is the
// peak of what runs in between. False where that is not possible.
bool reset_peak_rss();

}  // namespace imrad
