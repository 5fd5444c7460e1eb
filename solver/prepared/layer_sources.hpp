#pragma once
// What a layer is made of in a prepared scene: its input surfaces, its luminaires (with their
// photometry as a distribution in the luminaire's frame) and, for the sky's and the sun's
// layers, which part of natural light it is.
#include <optional>
#include <string>
#include <vector>

#include "solver/kernels/luminaire_kernel.hpp"

namespace imrad {

struct LuminaireEmitter {
  PointLuminaire luminaire;
  std::vector<double> band_factors;  // spectrum per computed band, Σ w_b s_b = 1
  std::string name;
  std::optional<double> lumens;  // as the scene gave it (kept by photometry changes)
  double spin_deg = 0.0;
};

// Natural light as a layer: the sky dome (with the ground below the horizon) or the sun.
enum class NaturalPart { none, sky, sun };

struct LayerSources {
  std::vector<int> surfaces;  // its input surfaces (not portals)
  std::vector<LuminaireEmitter> luminaires;
  double source_flux_lm = 0.0;  // luminaires + luminous surfaces + natural estimate (photometric)
  bool reflects = false;        // has a surface with ρ > 0
  NaturalPart natural = NaturalPart::none;
};

}  // namespace imrad
