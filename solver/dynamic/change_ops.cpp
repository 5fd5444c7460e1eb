#include "solver/dynamic/change_ops.hpp"

#include <chrono>

#include "solver/dynamic/change_corrections.hpp"

namespace imrad {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

ChangeStats apply_change(ImState& state, const Change& change, const ShootingOptions& options) {
  ChangeStats out;
  out.op = std::string(op_name(change.op));
  const auto start = Clock::now();
  const int iterations_before = state.stats().iterations;
  const int delta_shots_before = state.stats().delta_shots;
  const double source_before = state.prepared().total_source_flux_lm();
  const double ratio_before = source_before > 0.0 ? state.total_residue() / source_before : 0.0;

  std::visit([&](const auto& op) { correct(state, op, options, out); }, change.op);
  out.correction_s = seconds_since(start);

  if (!options.propagate_changes) {
    out.iterations = state.stats().iterations - iterations_before;
    return out;
  }
  // Propagation: the shooting loop continues from the corrected state.
  const auto propagate_start = Clock::now();
  ShootingOptions propagate = options;
  propagate.on_step = nullptr;
  propagate.delta_shots = options.delta_propagation;
  // As converged as before the change (a scratch solve ends below its criterion, after its
  // final sweep): stopping at the criterion would leave up to 1% of the flux unshot, of
  // either sign, on top of what the scratch solve leaves.
  propagate.target_ratio = ratio_before;
  solve(state, propagate);
  out.propagation_s = seconds_since(propagate_start);
  out.iterations = state.stats().iterations - iterations_before;
  out.delta_shots = state.stats().delta_shots - delta_shots_before;
  return out;
}

}  // namespace imrad
