#pragma once
// What a point sees of the sky through the portals: the pieces of the openings that reach it,
// each a direction and a cosine-weighted solid angle times the portals' transmittance. They
// depend on geometry only, so a new sky (set_sun, set_sky) is summed over them again without
// splitting a portal or casting a ray (issue 6; the paper recomputes them, §3.2).
#include <cstdint>
#include <span>

#include "solver/geometry/vec.hpp"
#include "solver/photometry/cie_sky.hpp"

namespace imrad {

// 8 bytes: the direction in octahedral coordinates (2 × 16 bits, within 5e-5 rad), and the
// weight π F T in sr, negative for a piece below the point's horizon (ground), so quantising
// the direction never moves a piece across the horizon.
struct SkyViewPiece {
  std::uint32_t direction = 0;
  float weight_sr = 0.0f;
};

SkyViewPiece make_sky_view_piece(const Vec3& unit_direction, double weight_sr, bool ground);
// The direction a piece stands for (unit, quantised).
Vec3 sky_view_direction(const SkyViewPiece& piece);

// E = Σ L(ω_i) w_i (lux): the sky's luminance at each sky piece, the ground's at each ground piece.
double sky_view_illuminance_lux(std::span<const SkyViewPiece> pieces, const SkyModel& sky);

}  // namespace imrad
