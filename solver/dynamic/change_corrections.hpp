#pragma once
// The correction of each op (paper §3), before propagation: one overload per alternative of
// ChangeOp, each in the file of its kind of change. apply_change (change_ops.cpp) visits.
#include "solver/dynamic/change.hpp"
#include "solver/shooting/im_state.hpp"
#include "solver/shooting/shooting.hpp"
#include "solver/stats.hpp"

namespace imrad {

// reflectance_change.cpp (§3.1)
void correct(ImState& state, const SetReflectance& op, const ShootingOptions& options,
             ChangeStats& out);
// flux_change.cpp (§3.1)
void correct(ImState& state, const ScaleFlux& op, const ShootingOptions& options, ChangeStats& out);
void correct(ImState& state, const SetLumens& op, const ShootingOptions& options, ChangeStats& out);
// luminaire_change.cpp (§3.1 for a spectrum that scales, else §3.2)
void correct(ImState& state, const SetSpectrum& op, const ShootingOptions& options,
             ChangeStats& out);
void correct(ImState& state, const SetPhotometry& op, const ShootingOptions& options,
             ChangeStats& out);
void correct(ImState& state, const Aim& op, const ShootingOptions& options, ChangeStats& out);
// sky_change.cpp (§3.2)
void correct(ImState& state, const SetSun& op, const ShootingOptions& options, ChangeStats& out);
void correct(ImState& state, const SetSky& op, const ShootingOptions& options, ChangeStats& out);
// geometry_change.cpp (§3.3)
void correct(ImState& state, const RemoveLayer& op, const ShootingOptions& options,
             ChangeStats& out);
void correct(ImState& state, const AddSurfaces& op, const ShootingOptions& options,
             ChangeStats& out);
void correct(ImState& state, const MoveLayer& op, const ShootingOptions& options, ChangeStats& out);

}  // namespace imrad
