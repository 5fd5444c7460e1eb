#include "solver/shooting/residues.hpp"

#include <tbb/parallel_for.h>

#include <cmath>

#include "solver/mesh/union_mesh.hpp"

namespace imrad {

double weighted_flux_lm(const InteractionMesh& mesh, const std::vector<double>& band_factors,
                        const std::vector<double>& weights) {
  std::vector<double> flux(static_cast<std::size_t>(mesh.band_count()));
  mesh.integrate(flux);
  double lm = 0.0;
  for (std::size_t b = 0; b < flux.size(); ++b) lm += weights[b] * band_factors[b] * flux[b];
  return lm;
}

ResidualFlux residual_flux(const InteractionMesh* im, const InteractionMesh* rm,
                           const ReceiverSurface& receiver, const std::vector<double>& weights) {
  ResidualFlux out;
  if (!receiver.reflects() || (im == nullptr && rm == nullptr)) return out;
  if (rm == nullptr || im == nullptr) {
    // One side is zero: ∫|IM| = ∫IM, exactly (illuminance is never negative).
    const double lm = weighted_flux_lm(im ? *im : *rm, receiver.reflectance, weights);
    out.absolute_lm = lm;
    out.signed_lm = im ? lm : -lm;
    return out;
  }
  // On the union of the two trees: the mean over each leaf's vertices of ρ|IM − RM|.
  const auto nb = weights.size();
  for_each_union_leaf(receiver.pieces, receiver.normal, {im, rm}, static_cast<int>(nb),
                      [&](const UnionLeaf& leaf) {
                        const std::size_t nv = leaf.polygon.size();
                        double abs_sum = 0.0, signed_sum = 0.0;
                        for (std::size_t v = 0; v < nv; ++v) {
                          double a = 0.0, s = 0.0;
                          for (std::size_t b = 0; b < nb; ++b) {
                            const double d = leaf.values[(0 * nv + v) * nb + b] -
                                             leaf.values[(1 * nv + v) * nb + b];
                            a += weights[b] * receiver.reflectance[b] * std::abs(d);
                            s += weights[b] * receiver.reflectance[b] * d;
                          }
                          abs_sum += a;
                          signed_sum += s;
                        }
                        const double area = polygon_area(leaf.polygon);
                        out.absolute_lm += area * abs_sum / static_cast<double>(nv);
                        out.signed_lm += area * signed_sum / static_cast<double>(nv);
                      },
                      true);
  return out;
}

namespace {

void refresh(SolverState& state, bool all, int emitter, int receivers_of) {
  const auto& weights = state.photopic_weights();
  const auto& receivers = state.receivers();
  tbb::parallel_for(std::size_t{0}, receivers.size(), [&](std::size_t i) {
    const ReceiverSurface& r = receivers[i];
    for (std::size_t e = 0; e < state.layer_count(); ++e) {
      const int ei = static_cast<int>(e);
      if (!all && ei != emitter && r.layer != receivers_of) continue;
      state.set_residue(ei, r.surface_id,
                        r.active() ? residual_flux(state.mesh(ei, r.surface_id),
                                                   state.residual_mesh(ei, r.surface_id), r, weights)
                                         .absolute_lm
                                   : 0.0);
    }
  });
}

}  // namespace

void refresh_residues(SolverState& state, int emitter, int receivers_of) {
  refresh(state, false, emitter, receivers_of);
}
void refresh_all_residues(SolverState& state) { refresh(state, true, -1, -1); }

}  // namespace imrad
