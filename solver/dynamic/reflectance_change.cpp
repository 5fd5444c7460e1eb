#include "solver/dynamic/change_corrections.hpp"

#include <algorithm>
#include <stdexcept>

#include "solver/dynamic/change_support.hpp"
#include "solver/shooting/residues.hpp"

namespace imrad {

using namespace change_support;

// ρ of every surface of the layer (paper §3.1: IM(L,·) scales by ρ_new / ρ_old when that is
// all L sends; otherwise L re-shoots).
void correct(ImState& state, const SetReflectance& op, const ShootingOptions&, ChangeStats& out) {
  const Scene& scene = state.prepared().scene();
  const int nb = state.prepared().bands();
  const int l = scene.find_layer(op.layer);
  if (l < 0) throw std::invalid_argument("no layer '" + op.layer + "'");
  std::vector<double> rho(static_cast<std::size_t>(nb));
  for (int b = 0; b < nb; ++b)
    rho[static_cast<std::size_t>(b)] = op.reflectance.size() == 1
                                           ? op.reflectance[0]
                                           : op.reflectance.at(static_cast<std::size_t>(b));
  if (nb == 1 && op.reflectance.size() > 1) {
    // A grey state keeps one band: the photometric mean of the new reflectance.
    double v = 0.0;
    for (std::size_t b = 0; b < op.reflectance.size(); ++b)
      v += scene.spectrum.photopic_weights[b] * op.reflectance[b];
    rho = {v};
  }
  // The light L sends is ρ E: scaling by ρ_new / ρ_old corrects IM(L,·) exactly when every
  // surface of L had the same ρ and L has no luminaires or luminous surfaces.
  LayerRecord& layer = state.layer(l);
  LayerSources& sources = state.scene_for_change().layer(l);
  bool scalable = sources.luminaires.empty() && sources.natural == NaturalPart::none;
  std::vector<double> old_rho;
  for (int s : sources.surfaces) {
    ReceiverSurface& r = state.scene_for_change().receiver(s);
    if (r.emits()) scalable = false;
    if (old_rho.empty()) old_rho = r.reflectance;
    if (r.reflectance != old_rho) scalable = false;
    r.reflectance = rho;
  }
  sources.reflects = false;
  for (double v : rho) sources.reflects = sources.reflects || v > 0.0;
  std::vector<double> factors(static_cast<std::size_t>(nb), 1.0);
  for (std::size_t b = 0; b < factors.size() && !old_rho.empty(); ++b) {
    if (old_rho[b] <= 0.0)
      scalable = false;
    else
      factors[b] = rho[b] / old_rho[b];
  }
  if (scalable) {
    out.meshes_scaled = scale_layer_meshes(state, l, factors);
    layer.sent_flux_lm *= photometric_value(factors, state.prepared().photopic_weights());
    layer.scale_received(photometric_value(factors, state.prepared().photopic_weights()));
    if (std::all_of(factors.begin(), factors.end(),
                    [&](double f) { return f == factors.front(); })) {
      // res(E,R) = ρ_R ∫|IM − RM| for R in L scales with ρ_R (paper §3.1: the correction
      // scales E's residue); res(L,·) is recomputed, IM(L,·) having scaled but not RM(L,·).
      for (int s : sources.surfaces)
        for (std::size_t e = 0; e < state.layer_count(); ++e)
          state.set_residue(static_cast<int>(e), s,
                            factors.front() * state.residue(static_cast<int>(e), s));
      refresh_residues(state, l, -1);
    } else {
      refresh_residues(state, l, l);  // IM(L,·) scaled; ρ changed on L's receivers
    }
  } else if (layer.shots > 0) {
    out.meshes_recomputed = reshoot(state, l);  // also res(·,R) for R in L, with the new ρ
  } else {
    refresh_residues(state, -1, l);  // ρ changed on L's receivers
  }
}

}  // namespace imrad
