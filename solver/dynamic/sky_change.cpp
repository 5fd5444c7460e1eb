#include "solver/dynamic/change_corrections.hpp"

#include <algorithm>
#include <stdexcept>

#include "solver/dynamic/change_support.hpp"
#include "solver/shooting/residues.hpp"

namespace imrad {
namespace {

// A new sky, or the sun alone (paper §3.2): both natural layers are deleted and recomputed
// (the sun lights the ground the sky sees).
void relight_natural(ImState& state, const SkySpec& spec, ChangeStats& out) {
  std::vector<int> natural;
  for (std::size_t l = 0; l < state.layer_count(); ++l)
    if (state.sources(static_cast<int>(l)).natural != NaturalPart::none)
      natural.push_back(static_cast<int>(l));
  state.set_sky(spec);
  for (std::size_t l = 0; l < state.layer_count(); ++l)
    if (state.sources(static_cast<int>(l)).natural != NaturalPart::none &&
        std::find(natural.begin(), natural.end(), static_cast<int>(l)) == natural.end())
      natural.push_back(static_cast<int>(l));
  for (int l : natural) {
    for (const ReceiverSurface& r : state.prepared().receivers())
      state.set_mesh(l, r.surface_id, nullptr);
    // A shot updates res(l,·); a layer the new sky no longer has keeps no meshes.
    if (state.sources(l).natural != NaturalPart::none)
      out.meshes_recomputed += change_support::reshoot(state, l);
    else
      refresh_residues(state, l, -1);
  }
}

}  // namespace

void correct(ImState& state, const SetSun& op, const ShootingOptions&, ChangeStats& out) {
  if (!state.prepared().sky_spec()) throw std::invalid_argument("set_sun needs a sky in the scene");
  SkySpec spec = *state.prepared().sky_spec();
  spec.sun = op.sun;
  relight_natural(state, spec, out);
}

void correct(ImState& state, const SetSky& op, const ShootingOptions&, ChangeStats& out) {
  if (!state.prepared().sky_spec()) throw std::invalid_argument("set_sky needs a sky in the scene");
  relight_natural(state, op.sky, out);
}

}  // namespace imrad
