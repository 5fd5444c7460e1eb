#pragma once
// Counter-based random numbers for the path-traced reference: the stream of one path is a
// pure function of (seed, point, sample), so results do not depend on how work is split
// between threads.
#include <cstdint>

namespace imrad {

class PathRng {
 public:
  PathRng(std::uint64_t seed, std::uint64_t point, std::uint64_t sample)
      : state_(mix(mix(mix(seed + kGamma) ^ (point + 1)) ^ (sample + 1))) {}

  // SplitMix64 (Steele, Lea & Flood, OOPSLA 2014): state advances by the golden gamma, the
  // output is the state through Stafford's mix13 finaliser.
  std::uint64_t next() {
    state_ += kGamma;
    return mix(state_);
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  static constexpr std::uint64_t kGamma = 0x9E3779B97F4A7C15ull;
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

}  // namespace imrad
