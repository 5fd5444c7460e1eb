#pragma once
// I(C, γ) of a luminaire: bilinear interpolation in a full type C table, total flux by
// integration over the sphere, rescaling to a given flux.
#include "solver/photometry/photometric_data.hpp"

namespace imrad {

class IntensityDistribution {
 public:
  IntensityDistribution() = default;
  explicit IntensityDistribution(PhotometricData data);

  // Candela in the direction (C, γ), degrees; C wraps modulo 360, γ is clamped to [0, 180]
  // and is 0 outside the table's γ range.
  double candela(double c_deg, double gamma_deg) const;
  // Φ = ∫ I dω over the sphere, integrating the bilinear interpolant (lm).
  double total_flux_lm() const { return total_flux_lm_; }
  // Same shape scaled by `factor` (lumens rescaling, dimming).
  IntensityDistribution scaled(double factor) const;
  double max_candela() const { return max_candela_; }
  const PhotometricData& data() const { return data_; }
  // A distribution restored as saved (io/state): the table with the flux and peak it had,
  // bit for bit (a rescaled one's flux is the original's times the factor, not a new
  // integral). Checks the table as the constructor does.
  static IntensityDistribution from_parts(PhotometricData data, double total_flux_lm,
                                          double max_candela);

 private:
  PhotometricData data_;
  double total_flux_lm_ = 0.0;
  double max_candela_ = 0.0;
};

// Built-in distributions (SPEC.md §2 luminaires.photometry objects).
PhotometricData isotropic_photometry(double candela);
PhotometricData lambertian_photometry(double peak_candela);  // I = I0 cos γ, 0 above γ = 90°

}  // namespace imrad
