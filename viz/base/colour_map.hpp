#pragma once
// The false colours of `imrad view` and `imrad render`: a perceptual map whose lightness rises
// steadily with the value, so that brighter light always reads brighter (and prints in grey),
// and the choice of a logarithmic scale. No VTK.
#include <array>

#include "viz/base/color_range.hpp"

namespace imrad {

// sRGB in [0, 1] at position t in [0, 1] (clamped): a fire map whose lightness rises in
// nearly equal steps from black through purple, crimson and orange to pale yellow (the look of
// the ParaView script's Inferno), distinct from a white background at the top.
std::array<double, 3> perceptual_colour(double t);

// A log scale unless asked otherwise when the brightest value is more than this many times the
// median of the positive values: a few bright patches over a much dimmer majority (sun patches
// in a room: 19× in daylit_office) rather than light spread over the whole range (a downlit
// office: 3×). Specks near 0 (a corner under a table) do not count, as they would against the
// smallest value.
inline constexpr double kLogScaleAboveRatio = 10.0;
inline constexpr double kLogScaleLowQuantile = 0.5;
bool log_scale_suits(const ValueStats& stats);

}  // namespace imrad
