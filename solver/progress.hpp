#pragma once
// The solver never prints: it reports progress through this callback.
#include <functional>
#include <string>

namespace imrad {

struct ProgressEvent {
  std::string phase;  // "build", "shoot", "results", ...
  std::string layer;  // the shooting layer, if any
  int iteration = 0;
  std::size_t done = 0, total = 0;  // receivers done in this phase
  double residue_ratio = 0.0;
  double threshold = 0.0;
  double elapsed_s = 0.0;
  double shot_s = 0.0;      // this shot's own wall time
  double estimate_s = 0.0;  // estimated time to convergence (0: unknown)
};

using ProgressCallback = std::function<void(const ProgressEvent&)>;

}  // namespace imrad
