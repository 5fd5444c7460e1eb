#pragma once
// The energy ledger behind stats.json's energy_lm. Each shot delivers exactly what it sent less
// what escaped (measured by rays), shared over the receivers in proportion to their meshes'
// flux: IM(l,·) counts with layer l's `booking` factor, RM(l,R) with the factor IM(l,R) had
// when it was copied. A reflecting layer's booked sent flux is its surfaces' booked reflected
// flux ρ Σ RM. Then emitted = absorbed + escaped + unshot − overshot exactly, every term ≥ 0
// and measured, none taking up another's error: the meshes' integration error (they hold exact
// point values, not exact fluxes) is what the booking factors differ from 1 by.
#include <vector>

#include "solver/shooting/im_state.hpp"

namespace imrad {

// After layer l's shot (its meshes final): books it. `sent_lm` and `escaped_lm` as the meshes
// and the rays measured them.
void book_shot(ImState& state, int l, double sent_lm, double escaped_lm);

// A delta shot (ShootingOptions::delta_shots) sends ρ Σ (IM − RM) of l's surfaces: before it
// (RM not yet copied), what the ledger counts it as sending and what IM(l,·) counts now.
struct DeltaBooking {
  double sent_booked_lm = 0.0;
  double received_booked_lm = 0.0;
};
DeltaBooking prepare_delta_booking(const ImState& state, int l);
// After it: books the delta, `sent_lm` and `escaped_lm` as measured of the delta alone.
void book_delta_shot(ImState& state, int l, const DeltaBooking& before, double sent_lm,
                     double escaped_lm);

struct EnergyTerms {
  double emitted_lm = 0.0, absorbed_lm = 0.0, escaped_lm = 0.0;
  // What surfaces reflect beyond what they have shot (to be shot), and, after a change that
  // took light away, what they have shot beyond what they reflect now (to be taken back).
  double unshot_lm = 0.0, overshot_lm = 0.0;
  std::vector<double> absorbed_by_layer_lm;  // by receiving layer
};

EnergyTerms energy_terms(const ImState& state);

}  // namespace imrad
