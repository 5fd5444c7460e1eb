#include "solver/dynamic/change_corrections.hpp"

#include <cmath>
#include <stdexcept>

#include "solver/photometry/intensity_distribution.hpp"

#include "solver/dynamic/change_support.hpp"
#include "solver/shooting/residues.hpp"

namespace imrad {

using namespace change_support;

void correct(ImState& state, const SetSpectrum& op, const ShootingOptions&, ChangeStats& out) {
  const int nb = state.prepared().bands();
  std::size_t k = 0;
  const int l = luminaire_layer(state, op.luminaire, k);
  LayerRecord& layer = state.layer(l);
  LayerSources& sources = state.scene_for_change().layer(l);
  LuminaireEmitter& e = sources.luminaires[k];
  // Spectra are normalised to the luminaire's lumens (Σ w_b s_b = 1): its light scales per
  // band by s_new / s_old, photometrically unchanged.
  std::vector<double> factors(static_cast<std::size_t>(nb), 1.0);
  bool scalable = true;
  if (nb == 1) {
    bool grey = true;
    for (double v : op.band_factors) grey = grey && std::abs(v - op.band_factors.front()) < 1e-12;
    if (!grey)
      throw std::invalid_argument(
          "set_spectrum to a coloured spectrum in a scene solved grey (one band): solve the "
          "changed scene from scratch");
  } else {
    if (op.band_factors.size() != static_cast<std::size_t>(nb))
      throw std::invalid_argument("set_spectrum: " + std::to_string(nb) + " band values expected");
    for (std::size_t b = 0; b < factors.size(); ++b) {
      if (e.band_factors.at(b) > 0.0)
        factors[b] = op.band_factors[b] / e.band_factors[b];
      else
        scalable = scalable && op.band_factors[b] == 0.0;  // a band it had no light in
    }
    e.band_factors = op.band_factors;
  }
  // The correction scales IM(L,·) (paper §3.1) when the luminaire is all L sends; with other
  // luminaires or surfaces in L its share is unknown and L re-shoots.
  scalable = scalable && sources.luminaires.size() == 1 && sources.surfaces.empty();
  if (scalable) {
    out.meshes_scaled = scale_layer_meshes(state, l, factors);
    refresh_residues(state, l, -1);  // only IM(L,·) changed
  } else if (layer.shots > 0) {
    out.meshes_recomputed = reshoot(state, l);
  }
}

// A new intensity table (paper §3.2): IM(L,·) is recomputed.
void correct(ImState& state, const SetPhotometry& op, const ShootingOptions&, ChangeStats& out) {
  if (!op.photometry) throw std::invalid_argument("set_photometry: no photometry to apply");
  std::size_t k = 0;
  const int l = luminaire_layer(state, op.luminaire, k);
  LayerSources& sources = state.scene_for_change().layer(l);
  LuminaireEmitter& e = sources.luminaires[k];
  const double flux = e.luminaire.distribution.total_flux_lm();
  IntensityDistribution d(*op.photometry);
  const double new_flux = d.total_flux_lm();
  // A luminaire whose flux was given (`lumens` in the scene, or a lumens / scale_flux
  // change since) keeps it; otherwise the file's own values.
  const bool keep = e.lumens.has_value();
  if (keep && new_flux > 0.0) d = d.scaled(*e.lumens / new_flux);
  e.luminaire.distribution = d;
  e.luminaire.max_lit_gamma_deg = max_lit_gamma_deg(d);
  sources.source_flux_lm += d.total_flux_lm() - flux;
  out.meshes_recomputed = reshoot(state, l);  // res(L,·) with it: nothing else changed
}

// A new aim (paper §3.2): IM(L,·) is recomputed.
void correct(ImState& state, const Aim& op, const ShootingOptions&, ChangeStats& out) {
  std::size_t k = 0;
  const int l = luminaire_layer(state, op.luminaire, k);
  LuminaireEmitter& e = state.scene_for_change().layer(l).luminaires[k];
  e.luminaire.frame = LuminaireFrame(op.aim, e.spin_deg);
  out.meshes_recomputed = reshoot(state, l);  // res(L,·) with it: nothing else changed
}

}  // namespace imrad
