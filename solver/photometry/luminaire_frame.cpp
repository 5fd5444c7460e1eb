#include "solver/photometry/luminaire_frame.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace imrad {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

}  // namespace

LuminaireFrame::LuminaireFrame(const Vec3& aim, double spin_deg) {
  const double length = aim.norm();
  if (!(length > 0.0) || !std::isfinite(length)) {
    throw std::invalid_argument("LuminaireFrame: aim must be a finite non-zero vector");
  }
  nadir_ = aim / length;
  // SPEC.md §2: C = 0 is +x projected onto the plane normal to aim, +y when aim is within 1° of ±x.
  const Vec3 reference =
      std::abs(nadir_.x()) > std::cos(1.0 * kDegToRad) ? Vec3::UnitY() : Vec3::UnitX();
  const Vec3 c0 = (reference - reference.dot(nadir_) * nadir_).normalized();
  const Vec3 c90 = c0.cross(nadir_);
  // spin_deg turns C = 0 towards C = 90 (a rotation about the aim).
  const double s = spin_deg * kDegToRad;
  c0_ = std::cos(s) * c0 + std::sin(s) * c90;
  c90_ = c0_.cross(nadir_);
}

LuminaireFrame LuminaireFrame::from_axes(const Vec3& nadir, const Vec3& c0, const Vec3& c90) {
  LuminaireFrame frame(nadir, 0.0);  // checks nadir is finite and non-zero
  frame.nadir_ = nadir;
  frame.c0_ = c0;
  frame.c90_ = c90;
  return frame;
}

PhotometricAngles LuminaireFrame::angles_of(const Vec3& direction) const {
  const double along = direction.dot(nadir_);
  const double x = direction.dot(c0_);
  const double y = direction.dot(c90_);
  // atan2 keeps γ accurate near 0 and 180 where acos would lose digits; a zero vector gives (0, 0).
  const double gamma_deg = std::atan2(std::hypot(x, y), along) * kRadToDeg;
  double c_deg = (x == 0.0 && y == 0.0) ? 0.0 : std::atan2(y, x) * kRadToDeg;
  if (c_deg < 0.0) c_deg += 360.0;
  if (c_deg >= 360.0) c_deg = 0.0;  // -tiny + 360 rounds to 360
  return {c_deg, gamma_deg};
}

Vec3 LuminaireFrame::direction_of(double c_deg, double gamma_deg) const {
  const double c = c_deg * kDegToRad;
  const double g = gamma_deg * kDegToRad;
  return std::cos(g) * nadir_ + std::sin(g) * (std::cos(c) * c0_ + std::sin(c) * c90_);
}

}  // namespace imrad
