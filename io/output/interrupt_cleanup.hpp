#pragma once
// Ctrl-C (SIGINT) and SIGTERM end a run as they always do, and leave no temporary file
// behind: the writes in flight register their temporary paths, and a watcher thread removes
// them before the signal takes the process down (SPEC.md §3: no output half-written, and no
// litter). Completed outputs are untouched, so the last complete time step stays readable.
#include <filesystem>

namespace imrad {

// Blocks SIGINT and SIGTERM in the calling thread (and so in every thread it starts later)
// and starts the watcher that receives them. Call once, first thing in main.
void clean_up_temporaries_on_interrupt();

// A temporary file or folder being written, for as long as the object lives.
class TemporaryInFlight {
 public:
  explicit TemporaryInFlight(std::filesystem::path path);
  ~TemporaryInFlight();
  TemporaryInFlight(const TemporaryInFlight&) = delete;
  TemporaryInFlight& operator=(const TemporaryInFlight&) = delete;

 private:
  std::filesystem::path path_;
};

}  // namespace imrad
