#include "solver/shooting/emitter_sources.hpp"

#include "solver/geometry/polygon_split.hpp"
#include "solver/kernels/polygon_form_factor.hpp"

namespace imrad {
namespace {

// True when every vertex lies on or behind the plane (point, normal): nothing in front.
bool all_behind(const std::vector<Polygon>& pieces, const Vec3& plane_point, const Vec3& normal,
                double tolerance_m) {
  for (const Polygon& piece : pieces)
    for (const Vec3& v : piece)
      if (normal.dot(v - plane_point) > tolerance_m) return false;
  return true;
}

// Whether a segment from the point to the polygon can meet one of the boxes.
bool segments_meet_any(const Polygon& polygon, const Vec3& point, const BoxSet& boxes) {
  Box3 node;
  for (const Vec3& v : polygon) node.extend(v);
  return boxes.segments_between_meet(node, Box3(point, point));
}

}  // namespace

EmitterIlluminance::EmitterIlluminance(const EmitterSet& set, int bands, const Vec3& normal,
                                       const std::vector<Polygon>& receiver_pieces,
                                       int exclude_surface, const RayCaster& rays,
                                       const VisibilitySettings& visibility,
                                       const GatherSettings& gather, CullCounters& cull,
                                       const OccluderCulling* occluders)
    : bands_(bands), normal_(normal), rays_(rays), visibility_(visibility), gather_(gather) {
  for (const Polygon& p : receiver_pieces)
    for (const Vec3& v : p) receiver_box_.extend(v);
  const double tol = visibility.ray_epsilon_m;
  // Behind a wall: every segment between the two crosses one blocker (the room next door).
  const auto occluded = [&](const std::vector<Polygon>& emitter) {
    return occluders != nullptr && !receiver_pieces.empty() &&
           occluders->separates_all(emitter, receiver_pieces);
  };
  for (const LuminaireEmitter* l : set.luminaires) {
    if (!receiver_pieces.empty()) {
      // The luminaire behind the receiver's plane: the receiver faces away.
      if (all_behind({Polygon{l->luminaire.position}}, receiver_pieces.front().front(), normal,
                     tol)) {
        ++cull.facing_away;
        continue;
      }
      // The receiver wholly beyond the lit cone (distributions dark above γ = 90°).
      if (l->luminaire.max_lit_gamma_deg <= 90.0 &&
          all_behind(receiver_pieces, l->luminaire.position, l->luminaire.frame.nadir(), tol)) {
        ++cull.culled_pairs;
        continue;
      }
    }
    if (occluded({Polygon{l->luminaire.position}})) {
      ++cull.culled_pairs;
      continue;
    }
    luminaires_.push_back(l);
  }
  natural_ = set.natural;
  if (natural_.part == NaturalPart::sun) {
    // No sun: nothing. A receiver facing away from the sun: culled.
    if (!natural_.sky->has_sun() || normal.dot(natural_.sky->sun_direction()) <= 0.0) {
      natural_.part = NaturalPart::none;
      ++cull.natural_light;
    }
  }
  if (natural_.part != NaturalPart::none && !receiver_pieces.empty() && natural_.portals &&
      !natural_.portals->empty()) {
    // With portals, daylight arrives only through them: a receiver behind every portal's
    // plane (outside the room), or with every portal behind its own plane, sees none.
    bool sees_a_portal = false;
    for (const PortalOpening& p : *natural_.portals) {
      const bool receiver_inside = !all_behind(receiver_pieces, p.polygon.front(), p.normal, tol);
      const bool portal_in_front =
          !all_behind({p.polygon}, receiver_pieces.front().front(), normal, tol);
      sees_a_portal =
          sees_a_portal || (receiver_inside && portal_in_front && !occluded({p.polygon}));
    }
    if (!sees_a_portal) {
      natural_.part = NaturalPart::none;
      ++cull.natural_light;
    }
  }
  // A receiver's sky view is kept per point (a probe's, exclude_surface −1, is not).
  if (natural_.part == NaturalPart::sky && natural_.sky_views != nullptr &&
      natural_.portals != nullptr && !natural_.portals->empty() && exclude_surface >= 0)
    sky_view_shard_ = &natural_.sky_views->shard(exclude_surface);
  for (const auto& tree : set.surfaces) {
    if (tree->surface_id == exclude_surface && exclude_surface >= 0) continue;
    if (tree->abs_flux_lm <= 0.0) continue;
    if (!receiver_pieces.empty()) {
      const bool receiver_behind_emitter =
          all_behind(receiver_pieces, tree->pieces.front().front(), tree->normal, tol);
      const bool emitter_behind_receiver =
          all_behind(tree->pieces, receiver_pieces.front().front(), normal, tol);
      if (receiver_behind_emitter || emitter_behind_receiver || occluded(tree->pieces)) {
        ++cull.culled_pairs;
        continue;
      }
    }
    surfaces_.push_back(tree.get());
  }
}

void EmitterIlluminance::only_through(const ObjectShadowCaster& rays) {
  through_rays_ = &rays;
  const BoxSet& boxes = rays.boxes();
  if (boxes.empty()) {  // no object: it changes nothing
    luminaires_.clear();
    surfaces_.clear();
    natural_.part = NaturalPart::none;
    return;
  }
  if (receiver_box_.isEmpty()) return;
  // The receiver's box grown by the vertex inset and ray offsets its points may lie off it.
  Box3 receiver = receiver_box_;
  const double margin_m = 4.0 * visibility_.ray_epsilon_m + 1e-4;
  receiver.min().array() -= margin_m;
  receiver.max().array() += margin_m;
  std::erase_if(luminaires_, [&](const LuminaireEmitter* l) {
    return !boxes.segments_between_meet(Box3(l->luminaire.position, l->luminaire.position),
                                        receiver);
  });
  std::erase_if(surfaces_, [&](const EmitterSurfaceTree* t) {
    Box3 emitter;
    for (const Polygon& p : t->pieces)
      for (const Vec3& v : p) emitter.extend(v);
    return !boxes.segments_between_meet(emitter, receiver);
  });
}

namespace {

// M F added to `out`, M the leaf's exitance interpolated at `c` from its vertices (Wachspress
// weights, linear on the leaf), clamped at zero unless the tree is a signed change.
void add_interpolated_exitance(const EmitterSurfaceTree& tree, const EmitterTreeNode& leaf,
                               const Vec3& c, double ff, std::vector<double>& weights,
                               std::span<double> out) {
  const std::size_t nb = out.size(), nv = leaf.polygon.size();
  wachspress_weights(leaf.polygon, tree.normal, c, weights);
  for (std::size_t b = 0; b < nb; ++b) {
    double m = 0.0;
    for (std::size_t v = 0; v < nv; ++v) m += weights[v] * leaf.vertex_exitance_bands[v * nb + b];
    out[b] += (tree.signed_exitance ? m : std::max(0.0, m)) * ff;
  }
}

}  // namespace

void EmitterIlluminance::gather_surface(const EmitterSurfaceTree& tree, const Vec3& point,
                                        std::span<double> out) {
  const auto nb = static_cast<std::size_t>(bands_);
  // The point must be in front of the emitter and the emitter in front of the point.
  if (tree.normal.dot(point - tree.pieces.front().front()) <= visibility_.ray_epsilon_m) return;
  stack_.clear();
  for (std::size_t r = 0; r < tree.root_count; ++r) stack_.push_back(static_cast<std::int32_t>(r));
  while (!stack_.empty()) {
    const EmitterTreeNode& node = tree.nodes[static_cast<std::size_t>(stack_.back())];
    stack_.pop_back();
    if (node.abs_exitance_lm_m2 <= 0.0) continue;
    if (through_rays_ != nullptr && !segments_meet_any(node.polygon, point, through_rays_->boxes()))
      continue;
    const Vec3 to_node = node.centroid - point;
    const double distance = to_node.norm();
    const double relative_size = node.diameter_m / distance;
    const bool small = relative_size < gather_.far_ratio;
    const bool uniform = uniform_enough(node.max_exitance_lm_m2 - node.min_exitance_lm_m2,
                                        relative_size, node.abs_exitance_lm_m2);
    // A small node of a reflecting surface: visibility from rays to its centroid and, when it
    // is large enough to be partly hidden (a thin occluder seen edge-on), to its corners.
    // Where they disagree the node is split; a leaf takes the clear fraction. Its light is its
    // mean exitance times its form factor when the exitance is uniform enough; otherwise the
    // sum over its uniform parts (form factors only, no more rays), so that where the bright
    // part is also the nearest it is weighted as such.
    double clear = 1.0;
    if (small && !tree.luminous) {
      if (point_polygon_form_factor(point, normal_, node.polygon) <= 0.0) continue;
      clear = clear_fraction(node, point, relative_size);
      if (clear <= 0.0) continue;
      if (clear < 1.0 && node.first_child >= 0) {
        stack_.push_back(node.first_child);
        stack_.push_back(node.first_child + 1);
        continue;
      }
    }
    if (small && !tree.luminous && !uniform) {
      add_unoccluded_parts(tree, node, point, out, clear);
      continue;
    }
    const bool far = small && uniform;
    // Luminous surfaces carry direct light: their visibility is always resolved by
    // subdivision, never by a single ray.
    const bool one_ray = far && !tree.luminous;
    if (!far && node.first_child >= 0) {
      stack_.push_back(node.first_child);
      stack_.push_back(node.first_child + 1);
      continue;
    }
    double ff = 0.0;
    if (one_ray) {
      // Exact unoccluded form factor of the node times its clear fraction.
      ff = clear * point_polygon_form_factor(point, normal_, node.polygon);
      if (ff <= 0.0) continue;
    } else if (tree.luminous || node.vertex_exitance_bands.empty()) {
      if (through_rays_ == nullptr) {
        ff = visible_form_factor(point, normal_, node.polygon, tree.normal, rays_, visibility_,
                                 counters_);
        if (ff <= 0.0) continue;
      } else {
        // Its splits follow the rays' answers: the light the object cuts is the difference of
        // the gathers without and with it, each split as a whole gather would split it.
        ff = visible_form_factor(point, normal_, node.polygon, tree.normal, through_rays_->rest(),
                                 visibility_, counters_) -
             visible_form_factor(point, normal_, node.polygon, tree.normal,
                                 through_rays_->with_object(), visibility_, counters_);
        if (ff == 0.0) continue;
      }
    } else {
      gather_near_leaf(tree, node, point, out);
      continue;
    }
    // E = M · F · V for a patch of uniform exitance.
    for (std::size_t b = 0; b < nb; ++b) out[b] += node.exitance_bands[b] * ff;
  }
}

bool EmitterIlluminance::uniform_enough(double spread_lm_m2, double relative_size,
                                        double abs_exitance_lm_m2) const {
  // ∫ (M − M̄) K dA over a part grows with the exitance's spread and with the kernel's
  // variation over it, both in proportion to its size: (spread / |M̄|) (size / distance)².
  return spread_lm_m2 * relative_size * relative_size <= gather_.uniformity * abs_exitance_lm_m2;
}

double EmitterIlluminance::clear_fraction(const EmitterTreeNode& node, const Vec3& point,
                                          double relative_size) {
  std::array<ShadowRay, 1 + kMaxProbedCorners> rays;
  std::size_t count = 0;
  const auto ray_to = [&](const Vec3& target) {
    const Vec3 d = target - point;
    const double length = d.norm();
    rays[count++] =
        ShadowRay{point, d / length, visibility_.ray_epsilon_m, length - visibility_.ray_epsilon_m};
  };
  ray_to(node.centroid);
  if (relative_size >= kProbedRelativeSize)
    for (const Vec3& corner : node.polygon)
      if (count < rays.size()) ray_to(corner + 0.02 * (node.centroid - corner));
  std::array<std::uint8_t, 1 + kMaxProbedCorners> blocked{};
  rays_.occluded(std::span<const ShadowRay>(rays.data(), count),
                 std::span<std::uint8_t>(blocked.data(), count));
  shadow_rays_ += count;
  std::size_t clear = 0;
  for (std::size_t k = 0; k < count; ++k) clear += blocked[k] == 0 ? 1 : 0;
  return static_cast<double>(clear) / static_cast<double>(count);
}

void EmitterIlluminance::add_unoccluded_parts(const EmitterSurfaceTree& tree,
                                              const EmitterTreeNode& top, const Vec3& point,
                                              std::span<double> out, double clear) {
  const auto nb = static_cast<std::size_t>(bands_);
  parts_.clear();
  parts_.push_back(&top);
  while (!parts_.empty()) {
    const EmitterTreeNode& node = *parts_.back();
    parts_.pop_back();
    if (node.abs_exitance_lm_m2 <= 0.0) continue;
    const double relative_size = node.diameter_m / (node.centroid - point).norm();
    const bool uniform = uniform_enough(node.max_exitance_lm_m2 - node.min_exitance_lm_m2,
                                        relative_size, node.abs_exitance_lm_m2);
    if (!uniform && node.first_child >= 0) {
      parts_.push_back(&tree.nodes[static_cast<std::size_t>(node.first_child)]);
      parts_.push_back(&tree.nodes[static_cast<std::size_t>(node.first_child + 1)]);
      continue;
    }
    if (!uniform && !node.vertex_exitance_bands.empty()) {
      add_unoccluded_leaf(tree, node, point, out, clear);
      continue;
    }
    const double ff = clear * point_polygon_form_factor(point, normal_, node.polygon);
    if (ff <= 0.0) continue;
    for (std::size_t b = 0; b < nb; ++b) out[b] += node.exitance_bands[b] * ff;
  }
}

void EmitterIlluminance::add_unoccluded_leaf(const EmitterSurfaceTree& tree,
                                             const EmitterTreeNode& leaf, const Vec3& point,
                                             std::span<double> out, double clear) {
  // The exitance is linear over the leaf: split until each piece is uniform enough, each at
  // the exitance interpolated at its centroid.
  const std::size_t nv = leaf.polygon.size();
  std::vector<double> weights(nv);
  const double leaf_spread = leaf.max_exitance_lm_m2 - leaf.min_exitance_lm_m2;
  std::vector<std::pair<Polygon, int>> pieces{{leaf.polygon, 0}};
  while (!pieces.empty()) {
    auto [polygon, depth] = std::move(pieces.back());
    pieces.pop_back();
    const Vec3 c = polygon_centroid(polygon);
    const double size = polygon_diameter(polygon);
    const double relative_size = size / (c - point).norm();
    if (!uniform_enough(leaf_spread * size / leaf.diameter_m, relative_size,
                        leaf.abs_exitance_lm_m2) &&
        depth < gather_.near_max_depth) {
      PolygonSplit halves = split_across_longest_edge(polygon, tree.normal);
      pieces.emplace_back(std::move(halves.first), depth + 1);
      pieces.emplace_back(std::move(halves.second), depth + 1);
      continue;
    }
    const double ff = clear * point_polygon_form_factor(point, normal_, polygon);
    if (ff <= 0.0) continue;
    add_interpolated_exitance(tree, leaf, c, ff, weights, out);
  }
}

void EmitterIlluminance::gather_near_leaf(const EmitterSurfaceTree& tree,
                                          const EmitterTreeNode& leaf, const Vec3& point,
                                          std::span<double> out) {
  // A reflecting leaf close to the point: its exitance varies linearly over it, and the
  // nearest part weighs most, so it is split (and thrown away) until its pieces are far,
  // each at the exitance interpolated at its centroid with one shadow ray.
  const std::size_t nv = leaf.polygon.size();
  std::vector<double> weights(nv);
  struct Piece {
    Polygon polygon;
    int depth;
  };
  std::vector<Piece> pieces{{leaf.polygon, 0}};
  const double leaf_spread = leaf.max_exitance_lm_m2 - leaf.min_exitance_lm_m2;
  while (!pieces.empty()) {
    Piece piece = std::move(pieces.back());
    pieces.pop_back();
    // A gather through an object: a piece none of whose segments to the point meet its boxes
    // sends nothing through it, nor do its halves.
    if (through_rays_ != nullptr &&
        !segments_meet_any(piece.polygon, point, through_rays_->boxes()))
      continue;
    const Vec3 c = polygon_centroid(piece.polygon);
    const Vec3 to_piece = c - point;
    const double distance = to_piece.norm();
    const double size = polygon_diameter(piece.polygon);
    // The exitance is linear over the leaf: a piece's spread is the leaf's in proportion.
    const double spread = leaf_spread * size / leaf.diameter_m;
    const double relative_size = size / distance;
    const bool far = relative_size < gather_.far_ratio &&
                     uniform_enough(spread, relative_size, leaf.abs_exitance_lm_m2);
    if (!far && piece.depth < gather_.near_max_depth) {
      PolygonSplit halves = split_across_longest_edge(piece.polygon, tree.normal);
      pieces.push_back(Piece{std::move(halves.first), piece.depth + 1});
      pieces.push_back(Piece{std::move(halves.second), piece.depth + 1});
      continue;
    }
    const double ff = point_polygon_form_factor(point, normal_, piece.polygon);
    if (ff <= 0.0) continue;
    if (distance > 2.0 * visibility_.ray_epsilon_m) {
      const ShadowRay ray{point, to_piece / distance, visibility_.ray_epsilon_m,
                          distance - visibility_.ray_epsilon_m};
      ++shadow_rays_;
      if (rays_.occluded(ray)) continue;
    } else if (through_rays_ != nullptr) {
      continue;  // touching the point: nothing can come between, with or without the object
    }
    add_interpolated_exitance(tree, leaf, c, ff, weights, out);
  }
}

void EmitterIlluminance::evaluate(std::span<const Vec3> points, std::span<double> out) {
  const auto nb = static_cast<std::size_t>(bands_);
  std::fill(out.begin(), out.end(), 0.0);
  std::vector<double> lux(points.size());
  for (const LuminaireEmitter* l : luminaires_) {
    luminaire_illuminance(l->luminaire, points, normal_, rays_, visibility_.ray_epsilon_m, lux,
                          shadow_rays_);
    for (std::size_t i = 0; i < points.size(); ++i)
      if (lux[i] > 0.0)
        for (std::size_t b = 0; b < nb; ++b) out[i * nb + b] += lux[i] * l->band_factors[b];
  }
  for (const EmitterSurfaceTree* tree : surfaces_)
    for (std::size_t i = 0; i < points.size(); ++i)
      gather_surface(*tree, points[i], out.subspan(i * nb, nb));
  if (sky_view_shard_ != nullptr) {
    const std::lock_guard lock(sky_view_shard_->mutex);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const SkyViewCache::Key key{points[i], normal_};
      const auto it = sky_view_shard_->views.find(key);
      const std::vector<SkyViewPiece>* view =
          it != sky_view_shard_->views.end() ? &it->second : nullptr;
      if (view == nullptr) {
        portal_sky_view(points[i], normal_, rays_, natural_.sky_sampling, *natural_.portals,
                        sky_counters_, sky_view_);
        view = natural_.sky_views->record(*sky_view_shard_, key, sky_view_);
        if (view == nullptr) view = &sky_view_;  // past the budget: not kept
      }
      const double natural_lux = sky_view_illuminance_lux(*view, *natural_.sky);
      for (std::size_t b = 0; b < nb; ++b) out[i * nb + b] += natural_lux;
    }
  } else if (natural_.part != NaturalPart::none) {
    static const std::vector<PortalOpening> kNoPortals;
    const auto& portals = natural_.portals ? *natural_.portals : kNoPortals;
    for (std::size_t i = 0; i < points.size(); ++i) {
      // Sky and sun are grey: the same photometric value in every band.
      const double natural_lux =
          natural_.part == NaturalPart::sky
              ? sky_illuminance_lux(points[i], normal_, *natural_.sky, rays_, natural_.sky_sampling,
                                    portals, sky_counters_)
              : sun_illuminance_lux(points[i], normal_, *natural_.sky, rays_, natural_.sun_sampling,
                                    portals, sky_counters_);
      for (std::size_t b = 0; b < nb; ++b) out[i * nb + b] += natural_lux;
    }
  }
}

}  // namespace imrad
