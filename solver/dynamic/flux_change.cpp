#include "solver/dynamic/change_corrections.hpp"

#include <stdexcept>

#include "solver/dynamic/change_support.hpp"
#include "solver/shooting/residues.hpp"

namespace imrad {

using namespace change_support;

namespace {

// A layer's sources or one luminaire scaled by a factor, or one luminaire to `value` lumens
// (`lumens`): IM(L,·) scales (paper §3.1) when the scaled light is all L sends.
void scale_sources(ImState& state, const std::string& layer_name, const std::string& luminaire,
                   bool lumens, double value, ChangeStats& out) {
  const Scene& scene = state.prepared().scene();
  const int nb = state.prepared().bands();
  int l = -1;
  double factor = 1.0;
  if (lumens || !luminaire.empty()) {
    std::size_t k = 0;
    l = luminaire_layer(state, luminaire, k);
    LayerSources& sources = state.scene_for_change().layer(l);
    LuminaireEmitter& e = sources.luminaires[k];
    const double flux = e.luminaire.distribution.total_flux_lm();
    factor = lumens ? (flux > 0.0 ? value / flux : 1.0) : value;
    e.luminaire.distribution = e.luminaire.distribution.scaled(factor);
    e.lumens = flux * factor;  // the flux now given: kept by a later set_photometry
    sources.source_flux_lm += (factor - 1.0) * flux;
    // One luminaire of several: its share of IM(L,·) is unknown, so the layer re-shoots.
    if (sources.luminaires.size() > 1 || !sources.surfaces.empty()) {
      out.meshes_recomputed = reshoot(state, l);  // res(L,·) with it
      factor = 1.0;
      l = -1;
    }
  } else {
    l = scene.find_layer(layer_name);
    if (l < 0) throw std::invalid_argument("no layer '" + layer_name + "'");
    factor = value;
    LayerSources& layer = state.scene_for_change().layer(l);
    for (LuminaireEmitter& e : layer.luminaires) {
      e.luminaire.distribution = e.luminaire.distribution.scaled(factor);
      e.lumens = e.luminaire.distribution.total_flux_lm();  // kept by a later set_photometry
    }
    for (int s : layer.surfaces) {
      ReceiverSurface& r = state.scene_for_change().receiver(s);
      if (!r.emits()) continue;
      for (double& m : r.exitance_lm_m2) m *= factor;
    }
    layer.source_flux_lm *= factor;
    // A layer that also reflects: its reflected part does not scale; re-shoot it.
    if (layer.reflects || layer.natural != NaturalPart::none) {
      out.meshes_recomputed = reshoot(state, l);  // res(L,·) and res(·,R) for R in L with it
      l = -1;
    }
  }
  if (l >= 0) {
    out.meshes_scaled =
        scale_layer_meshes(state, l, std::vector<double>(static_cast<std::size_t>(nb), factor));
    state.layer(l).sent_flux_lm *= factor;
    state.layer(l).scale_received(factor);
    refresh_residues(state, l, -1);  // only IM(L,·) changed
  }
}

}  // namespace

void correct(ImState& state, const ScaleFlux& op, const ShootingOptions&, ChangeStats& out) {
  scale_sources(state, op.layer, op.luminaire, false, op.factor, out);
}

void correct(ImState& state, const SetLumens& op, const ShootingOptions&, ChangeStats& out) {
  scale_sources(state, "", op.luminaire, true, op.lumens_lm, out);
}

}  // namespace imrad
