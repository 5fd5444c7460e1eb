#pragma once
// Sky luminance distributions (SPEC.md §2 "sky"): the 15 CIE standard general skies of
// ISO 15469:2004 / CIE S 011/E:2003, the traditional CIE overcast sky of 1955 and the uniform
// sky, scaled so that the unobstructed sky gives diffuse_horizontal_lux on a horizontal plane,
// plus the ground below the horizon and the sun's direct beam. This is the one place where sky
// scaling lives.
//
// Conventions: +z up, +y north, +x east; azimuth clockwise from north towards east, so the
// direction of altitude a, azimuth A is (sin A cos a, cos A cos a, sin a).
#include <vector>

#include "solver/geometry/vec.hpp"
#include "solver/photometry/sky_patches.hpp"
#include "solver/photometry/sky_spec.hpp"

namespace imrad {

// Gradation (a, b) and scattering indicatrix (c, d, e) of one CIE standard general sky.
struct CieSkyParameters {
  double a, b, c, d, e;
};

// CIE S 011/E:2003 Table 1, types 1..15 (throws std::invalid_argument for any other type).
CieSkyParameters cie_standard_sky_parameters(int type);

// Unit direction of (altitude, azimuth) in degrees, in the convention above.
Vec3 direction_from_altitude_azimuth(double altitude_deg, double azimuth_deg);

class SkyModel {
 public:
  // The sun angles place the sun in the luminance pattern (types 1..15; the others ignore them)
  // and give the direction of the direct beam. There is a direct beam only when spec.sun is
  // set, the sun is above the horizon and its direct_normal_lux > 0 (see has_sun()).
  // Integrates the sky once, patch by patch (sky_patches.hpp; about 0.15 M luminance
  // evaluations, ~30 ms): the sum of the patches' vertical components is the normalising integral
  // ∫ L_rel cos Z dω, and the patches are what the sky kernel sums.
  SkyModel(const SkySpec& spec, double sun_altitude_deg, double sun_azimuth_deg,
           int hemisphere_patches = kDefaultSkyPatches);

  // Luminance seen looking along the unit `direction` from inside the scene: the sky above the
  // horizon (z >= 0), the uniform Lambertian ground below it.
  double luminance_cd_m2(const Vec3& direction) const;
  // L / L_zenith above the horizon (z < 0 is treated as the horizon).
  double relative_luminance(const Vec3& direction) const;
  double zenith_luminance_cd_m2() const { return zenith_luminance_cd_m2_; }
  // ground_reflectance · E_h,global / π.
  double ground_luminance_cd_m2() const { return ground_luminance_cd_m2_; }

  double diffuse_horizontal_lux() const { return diffuse_horizontal_lux_; }
  // diffuse + direct_normal · sin(sun altitude) (no direct part without a beam).
  double global_horizontal_lux() const;
  // ∫ L_rel cos Z dω over the upper hemisphere (L_zenith = diffuse_horizontal / this).
  double relative_horizontal_integral() const { return relative_horizontal_integral_; }

  // Sky patches above the horizon, then ground patches below it, in absolute units.
  const std::vector<SkyPatch>& patches() const { return patches_; }

  bool has_sun() const { return has_sun_; }
  const Vec3& sun_direction() const { return sun_direction_; }  // unit, towards the sun
  double sun_altitude_deg() const { return sun_altitude_deg_; }
  double sun_azimuth_deg() const { return sun_azimuth_deg_; }
  double sun_direct_normal_lux() const { return has_sun_ ? direct_normal_lux_ : 0.0; }
  int type() const { return type_; }

 private:
  double indicatrix(double chi_rad) const;
  double gradation(double cos_zenith) const;

  int type_ = 1;
  CieSkyParameters parameters_{};
  double sun_altitude_deg_ = 0.0, sun_azimuth_deg_ = 0.0;
  Vec3 sun_direction_ = Vec3::UnitZ();
  double direct_normal_lux_ = 0.0;
  bool has_sun_ = false;
  double diffuse_horizontal_lux_ = 0.0;
  double ground_reflectance_ = 0.0;
  double relative_scale_ = 1.0;  // 1 / (f(Z_s) φ(0)) for the CIE skies
  double relative_horizontal_integral_ = 1.0;
  double zenith_luminance_cd_m2_ = 0.0;
  double ground_luminance_cd_m2_ = 0.0;
  std::vector<SkyPatch> patches_;
};

// Altitude and azimuth the pattern uses when a scene's sky has no sun (documented default:
// a sun high in the south, only relevant for the types with an indicatrix).
inline constexpr double kSunlessPatternAltitudeDeg = 45.0;
inline constexpr double kSunlessPatternAzimuthDeg = 180.0;

// The sky of a scene: the sun from its angles, or from latitude/longitude/datetime
// (sun_position); without a sun, the pattern's sun at the defaults above and no direct beam.
SkyModel make_sky_model(const SkySpec& spec, int hemisphere_patches = kDefaultSkyPatches);

}  // namespace imrad
