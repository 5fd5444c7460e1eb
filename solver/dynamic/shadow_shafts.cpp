#include "solver/dynamic/shadow_shafts.hpp"

#include <tbb/parallel_for.h>

#include <cmath>
#include <numbers>

#include "solver/kernels/sky_kernel.hpp"

namespace imrad {
namespace {

Box3 pieces_box(const std::vector<Polygon>& pieces) {
  Box3 b;
  for (const Polygon& p : pieces)
    for (const Vec3& v : p) b.extend(v);
  return b;
}

Box3 grown(Box3 b, double margin_m) {
  b.min().array() -= margin_m;
  b.max().array() += margin_m;
  return b;
}

}  // namespace

std::vector<Box3> surface_boxes(const ImState& state, std::span<const int> surfaces) {
  // Rays start and stop a few offsets off surfaces; a millionth of the scene covers roundoff.
  const double margin_m = 10.0 * state.prepared().visibility().ray_epsilon_m +
                          1e-6 * state.prepared().scene_diameter_m();
  std::vector<Box3> out;
  for (int s : surfaces)
    out.push_back(grown(
        pieces_box(state.prepared().receivers()[static_cast<std::size_t>(s)].pieces), margin_m));
  return out;
}

ShadowShafts::ShadowShafts(const ImState& state, int l, std::span<const Box3> object)
    : state_(state), object_(object.begin(), object.end()), object_for_sun_(object_) {
  const LayerSources& layer = state.sources(l);
  const auto& receivers = state.prepared().receivers();
  for (const LuminaireEmitter& e : layer.luminaires)
    emitters_.emplace_back(e.luminaire.position, e.luminaire.position);
  for (int s : layer.surfaces)
    if (receivers[static_cast<std::size_t>(s)].active())
      emitters_.push_back(pieces_box(receivers[static_cast<std::size_t>(s)].pieces));
  for (const PortalOpening& p : state.prepared().portals())
    openings_.push_back(pieces_box({p.polygon}));
  sky_ = layer.natural == NaturalPart::sky && state.prepared().sky() != nullptr;
  sun_ = layer.natural == NaturalPart::sun && state.prepared().sky() != nullptr &&
         state.prepared().sky()->has_sun();
  if (sun_) sun_direction_ = state.prepared().sky()->sun_direction();
  // Rays to the solar disc's rim leave the beam's axis by its angular radius (with margin),
  // by at most that times the farthest a receiver and the object lie apart (the scene as it
  // is now: added surfaces may lie beyond the scene the state was built from).
  Box3 extent;
  for (const ReceiverSurface& r : receivers)
    if (r.active()) extent.extend(pieces_box(r.pieces));
  for (const Box3& b : object_) extent.extend(b);
  const double rim_m =
      extent.diagonal().norm() * std::tan((kSunAngularRadiusDeg + 0.05) * std::numbers::pi / 180.0);
  for (Box3& b : object_for_sun_) b = grown(b, rim_m);
  for (const Box3& b : object_) object_hull_.extend(b);
  for (const Box3& b : object_for_sun_) object_for_sun_hull_.extend(b);
  // Shadow rays start at vertices moved inside their patch by the vertex inset, off the
  // surface by the ray offset: up to both outside a patch's box (beyond an opening, a shift
  // of the start grows with distance, so the receiver's box is grown, not the object's).
  receiver_margin_m_ = 2.0 * (state.prepared().refinement(1.0).vertex_inset_m +
                              state.prepared().visibility().ray_epsilon_m) +
                       1e-6 * state.prepared().scene_diameter_m();
}

bool ShadowShafts::may_change(const Box3& patch_box) const {
  // Without openings the sky is summed over patches whose edge rays may leave slightly behind
  // a tilted receiver's plane: every receiver may change.
  if (sky_ && openings_.empty() && !object_.empty()) return true;
  const Box3 patch = grown(patch_box, receiver_margin_m_);
  // The hull of the object's boxes first: a segment or ray that misses it misses them all.
  const auto meets = [&](const Box3& o, const Box3& o_sun) {
    for (const Box3& e : emitters_)
      if (segments_between_meet(e, patch, o)) return true;
    if (sky_)
      for (const Box3& p : openings_)
        if (rays_through_meet(patch, p, o)) return true;
    return sun_ && rays_along_meet(patch, sun_direction_, o_sun);
  };
  if (object_.size() > 1 && !meets(object_hull_, object_for_sun_hull_)) return false;
  for (std::size_t k = 0; k < object_.size(); ++k)
    if (meets(object_[k], object_for_sun_[k])) return true;
  return false;
}

bool ShadowShafts::may_change(const Polygon& patch) const {
  return !patch.empty() && may_change(pieces_box({patch}));
}

std::vector<char> ShadowShafts::receivers() const {
  const auto& receivers = state_.prepared().receivers();
  std::vector<char> flagged(receivers.size(), 0);
  tbb::parallel_for(std::size_t{0}, receivers.size(), [&](std::size_t i) {
    const ReceiverSurface& r = receivers[i];
    if (!r.active() || r.pieces.empty()) return;
    flagged[i] = may_change(pieces_box(r.pieces)) ? 1 : 0;
  });
  return flagged;
}

}  // namespace imrad
