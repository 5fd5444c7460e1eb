#pragma once
// res(E,R) = ρ_R ∫_R |IM(E,R) − RM(E,R)| dA (paper §2.3, Fig. 2.5; SPEC.md §1), photometric lm.
#include "solver/mesh/interaction_mesh.hpp"
#include "solver/shooting/im_state.hpp"

namespace imrad {

struct ResidualFlux {
  double absolute_lm = 0.0;  // ρ ∫ |IM − RM|: the residue
  double signed_lm = 0.0;    // ρ ∫ (IM − RM): unshot flux in the energy balance
};

// Either mesh may be null (absent = zero illuminance).
ResidualFlux residual_flux(const InteractionMesh* im, const InteractionMesh* rm,
                           const ReceiverSurface& receiver, const std::vector<double>& weights);

// ∫ Σ_b w_b f_b E_b dA of one mesh with per-band factors f (1 − ρ for absorption, 1 for
// received flux).
double weighted_flux_lm(const InteractionMesh& mesh, const std::vector<double>& band_factors,
                        const std::vector<double>& weights);

// res(E,R) recomputed for the pairs a change touched: E = `emitter` on every R (its IM(E,·)
// changed) and every E on the surfaces of layer `receivers_of` (their ρ or RM changed); −1:
// none. refresh_all_residues does every pair.
void refresh_residues(ImState& state, int emitter, int receivers_of);
void refresh_all_residues(ImState& state);

}  // namespace imrad
