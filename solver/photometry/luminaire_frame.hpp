#pragma once
// The photometric frame of a luminaire (SPEC.md §2): γ = 0 along `aim`; C = 0 is +x projected
// onto the plane normal to aim (+y when aim is within 1° of ±x); C = 90 is C0 × aim; spin_deg
// turns C = 0 towards C = 90.
#include "solver/geometry/vec.hpp"

namespace imrad {

struct PhotometricAngles {
  double c_deg;      // [0, 360)
  double gamma_deg;  // [0, 180]
};

class LuminaireFrame {
 public:
  LuminaireFrame(const Vec3& aim, double spin_deg);

  // Angles of a world direction leaving the luminaire (need not be unit, must be non-zero).
  PhotometricAngles angles_of(const Vec3& direction) const;
  // Unit world direction of (C, γ).
  Vec3 direction_of(double c_deg, double gamma_deg) const;

  const Vec3& nadir() const { return nadir_; }
  const Vec3& c0() const { return c0_; }
  const Vec3& c90() const { return c90_; }
  // A frame restored as saved (io/state), axes bit for bit; they must be orthonormal.
  static LuminaireFrame from_axes(const Vec3& nadir, const Vec3& c0, const Vec3& c90);

 private:
  Vec3 nadir_, c0_, c90_;
};

}  // namespace imrad
