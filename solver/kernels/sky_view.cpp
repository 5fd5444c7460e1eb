#include "solver/kernels/sky_view.hpp"

#include <algorithm>
#include <cmath>

namespace imrad {
namespace {

constexpr double kQuantum = 32767.0;  // 15 bits per coordinate
constexpr std::uint32_t kCoordinateMask = 0x7FFFU;
constexpr std::uint32_t kGroundBit = 1U << 30U;
constexpr std::uint32_t kBlockedBit = 1U << 31U;

// Octahedral map of the unit sphere onto [-1, 1]² (Meyer et al. 2010, "On floating-point
// normal vectors"): quantisation error is nearly uniform over directions.
Vec2 to_octahedron(const Vec3& d) {
  const double l1 = std::abs(d.x()) + std::abs(d.y()) + std::abs(d.z());
  Vec2 p(d.x() / l1, d.y() / l1);
  if (d.z() < 0.0) {
    const Vec2 folded((1.0 - std::abs(p.y())) * (p.x() >= 0.0 ? 1.0 : -1.0),
                      (1.0 - std::abs(p.x())) * (p.y() >= 0.0 ? 1.0 : -1.0));
    p = folded;
  }
  return p;
}

Vec3 from_octahedron(const Vec2& p) {
  Vec3 d(p.x(), p.y(), 1.0 - std::abs(p.x()) - std::abs(p.y()));
  if (d.z() < 0.0) {
    const double x = d.x();
    d.x() = (1.0 - std::abs(d.y())) * (x >= 0.0 ? 1.0 : -1.0);
    d.y() = (1.0 - std::abs(x)) * (d.y() >= 0.0 ? 1.0 : -1.0);
  }
  return d.normalized();
}

std::uint32_t quantise(double u) {
  return static_cast<std::uint32_t>(std::lround((std::clamp(u, -1.0, 1.0) + 1.0) * 0.5 * kQuantum));
}

double dequantise(std::uint32_t q) {
  return 2.0 * static_cast<double>(q) / kQuantum - 1.0;
}

}  // namespace

SkyViewPiece make_sky_view_piece(const Vec3& unit_direction, double weight_sr, bool ground) {
  const Vec2 p = to_octahedron(unit_direction);
  SkyViewPiece piece;
  piece.code = quantise(p.x()) << 15U | quantise(p.y()) | (ground ? kGroundBit : 0U);
  piece.weight_sr = static_cast<float>(weight_sr);
  return piece;
}

Vec3 sky_view_direction(const SkyViewPiece& piece) {
  return from_octahedron(Vec2(dequantise(piece.code >> 15U & kCoordinateMask),
                              dequantise(piece.code & kCoordinateMask)));
}

bool sky_view_ground(const SkyViewPiece& piece) {
  return (piece.code & kGroundBit) != 0U;
}
bool sky_view_blocked(const SkyViewPiece& piece) {
  return (piece.code & kBlockedBit) != 0U;
}
void set_sky_view_blocked(SkyViewPiece& piece, bool blocked) {
  piece.code = blocked ? piece.code | kBlockedBit : piece.code & ~kBlockedBit;
}

double sky_view_illuminance_lux(std::span<const SkyViewPiece> pieces, const SkyModel& sky) {
  double sky_sum = 0.0, ground_sr = 0.0;
  for (const SkyViewPiece& piece : pieces) {
    if (sky_view_blocked(piece)) continue;
    if (sky_view_ground(piece)) {
      ground_sr += static_cast<double>(piece.weight_sr);
    } else {
      // relative_luminance treats a direction quantised just below the horizon as on it.
      sky_sum +=
          static_cast<double>(piece.weight_sr) * sky.relative_luminance(sky_view_direction(piece));
    }
  }
  return sky.zenith_luminance_cd_m2() * sky_sum + sky.ground_luminance_cd_m2() * ground_sr;
}

}  // namespace imrad
