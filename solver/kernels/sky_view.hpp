#pragma once
// What a point sees of the sky through the portals: the pieces of the openings in front of it,
// each a direction and a cosine-weighted solid angle times the portals' transmittance, and
// whether its ray is blocked. They depend on geometry only, so a new sky (set_sun, set_sky) is
// summed over them again without splitting a portal or casting a ray, and a change of geometry
// casts their rays again without splitting (issue 6; the paper recomputes them, §3.2).
#include <cstdint>
#include <span>

#include "solver/geometry/vec.hpp"
#include "solver/photometry/cie_sky.hpp"

namespace imrad {

// 8 bytes: the direction in octahedral coordinates (2 × 15 bits, within 1.6e-4 rad; a piece
// spans ~0.03 rad), a flag for a piece below the point's horizon (ground: quantising the
// direction never moves a piece across the horizon), a flag for a blocked ray, and the weight
// π F T in sr.
struct SkyViewPiece {
  std::uint32_t code = 0;
  float weight_sr = 0.0f;
};

SkyViewPiece make_sky_view_piece(const Vec3& unit_direction, double weight_sr, bool ground);
// The direction a piece stands for (unit, quantised): where its ray goes.
Vec3 sky_view_direction(const SkyViewPiece& piece);
bool sky_view_ground(const SkyViewPiece& piece);
bool sky_view_blocked(const SkyViewPiece& piece);
void set_sky_view_blocked(SkyViewPiece& piece, bool blocked);

// E = Σ L(ω_i) w_i (lux) over the pieces not blocked: the sky's luminance at each sky piece,
// the ground's at each ground piece.
double sky_view_illuminance_lux(std::span<const SkyViewPiece> pieces, const SkyModel& sky);

}  // namespace imrad
