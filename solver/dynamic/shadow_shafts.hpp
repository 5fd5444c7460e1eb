#pragma once
// Where a geometry change can shadow or unshadow one layer's light (paper §3.3 re-shoots the
// whole layer; only a receiver, or a patch, whose view of the layer's emitters the object can
// cut needs it): shaft tests between each emitter part (a luminaire, a surface, an opening the
// daylight enters by, the sun's beam) and the receiver's box, against the boxes of the
// object's surfaces.
#include <span>
#include <vector>

#include "solver/geometry/shaft.hpp"
#include "solver/shooting/im_state.hpp"

namespace imrad {

// Boxes of the surfaces (as the state holds them now), grown by a margin for the rays' offsets.
std::vector<Box3> surface_boxes(const ImState& state, std::span<const int> surfaces);

class ShadowShafts {
 public:
  // Layer `l`'s emitter parts as the state holds them; `object`: where surfaces appear or
  // disappear (where they were and where they are).
  ShadowShafts(const ImState& state, int l, std::span<const Box3> object);

  // Whether the light of the layer on a patch (its box, or its polygon's) can change.
  bool may_change(const Box3& patch) const;
  bool may_change(const Polygon& patch) const;

  // Per receiver (indexed like state.prepared().receivers()); inactive receivers are never flagged.
  std::vector<char> receivers() const;

 private:
  const ImState& state_;
  std::vector<Box3> object_, object_for_sun_;
  Box3 object_hull_, object_for_sun_hull_;  // bounds of the boxes: one test rules most out
  std::vector<Box3> emitters_;              // luminaires and surfaces: light along segments
  std::vector<Box3> openings_;  // daylight: rays through the openings, beyond them to the sky
  bool sky_ = false, sun_ = false;
  Vec3 sun_direction_ = Vec3::UnitZ();
  double receiver_margin_m_ = 0.0;
};

}  // namespace imrad
