#pragma once
// Where the discontinuity lines cross a patch, and the probes that tell whether the light
// really changes there (a line is a candidate: the edge casting it may be hidden there).
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "solver/geometry/polygon.hpp"
#include "solver/mesh/discontinuity_line.hpp"

namespace imrad {

struct LineChord {
  std::uint32_t line = 0;  // index into the receiver's lines
  Vec3 a, b;               // the part of the line's segment inside the patch
  Vec3 cut_normal;         // unit, in the plane, across the line
  double length_m = 0.0;
};

// The lines of `candidates` whose segment crosses the convex polygon and leave at least
// `min_width_m` of it on each side, longest chord first.
std::vector<LineChord> crossing_chords(const Polygon& polygon, const Vec3& normal,
                                       const DiscontinuityLines& lines,
                                       std::span<const std::uint32_t> candidates,
                                       double min_width_m);

// Two points inside the polygon either side of the chord's midpoint (fewer where the polygon
// is too thin there): where the light on each side of a real discontinuity shows.
std::vector<Vec3> chord_probes(const LineChord& chord, const Polygon& polygon, const Vec3& normal);

}  // namespace imrad
