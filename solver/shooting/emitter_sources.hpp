#pragma once
// The light a layer sends, seen from one receiver: its luminaires and its surfaces (as
// emitter trees of mean exitance), culled against the receiver once, then evaluated at the
// receiver's points (the PointIlluminance the mesh builder refines against).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "solver/geometry/occluder_culling.hpp"
#include "solver/geometry/shaft.hpp"
#include "solver/kernels/luminaire_kernel.hpp"
#include "solver/kernels/sky_kernel.hpp"
#include "solver/kernels/sky_view_cache.hpp"
#include "solver/kernels/visible_form_factor.hpp"
#include "solver/mesh/mesh_builder.hpp"
#include "solver/prepared/layer_sources.hpp"
#include "solver/raycast/object_shadow_caster.hpp"
#include "solver/shooting/emitter_tree.hpp"

namespace imrad {

// Natural light as a layer: the sky dome (with the ground below the horizon) or the sun.
struct NaturalLight {
  using Part = NaturalPart;
  Part part = Part::none;
  const SkyModel* sky = nullptr;
  const std::vector<PortalOpening>* portals = nullptr;  // empty: the whole hemisphere is sampled
  SkySampling sky_sampling;
  SunSampling sun_sampling;
  // Where receivers' views of the sky through the portals are kept (null: not kept).
  SkyViewCache* sky_views = nullptr;
};

struct EmitterSet {
  std::vector<const LuminaireEmitter*> luminaires;
  std::vector<std::shared_ptr<const EmitterSurfaceTree>> surfaces;
  NaturalLight natural;
  bool empty() const {
    return luminaires.empty() && surfaces.empty() && natural.part == NaturalPart::none;
  }
};

struct CullCounters {
  std::uint64_t culled_pairs = 0;
  std::uint64_t facing_away = 0;
  std::uint64_t natural_light = 0;
};

struct GatherSettings {
  // An emitter tree node smaller than far_ratio × its distance is used whole (Lambert's
  // formula on its polygon at its mean exitance, one shadow ray to its centroid); closer
  // leaves get the subdivided-visibility kernel.
  double far_ratio = 0.5;
  // ... and at its mean exitance only when that is uniform enough over it:
  // (max − min) (diameter / distance)² ≤ uniformity · mean |M|. Else the node still takes one
  // shadow ray, and its light is Σ M F over its parts that are uniform enough (form factors
  // only). Mean exitance times the form factor misses ∫ (M − M̄) K dA, which grows with the
  // exitance's spread and the kernel's variation over the node; where the bright part of an
  // emitter is also the nearest (a luminaire's pool of light seen from above) the loss is
  // one-sided and biases interreflected light low (docs/maintainer/method.md).
  double uniformity = 0.02;

  // The rule tightens with the refinement threshold, so the gather converges as the settings
  // do: uniformity = kUniformityPerError × relative_error (0.02 at the default 1%).
  static constexpr double kUniformityPerError = 2.0;
  static GatherSettings for_relative_error(double relative_error) {
    GatherSettings g;
    g.uniformity = kUniformityPerError * relative_error;
    return g;
  }
  // Near leaves are subdivided (exitance interpolated linearly) down to far pieces, at most
  // this deep.
  int near_max_depth = 24;
};

// Evaluates an EmitterSet at points sharing one normal (a receiver's, or a probe's).
class EmitterIlluminance final : public PointIlluminance {
 public:
  // Culls the set against the receiver's pieces (none: a probe, culled per point): by planes,
  // and with `occluders` by a blocker that meets every segment between emitter and receiver.
  // `exclude_surface` drops a receiver's own surface.
  EmitterIlluminance(const EmitterSet& set, int bands, const Vec3& normal,
                     const std::vector<Polygon>& receiver_pieces, int exclude_surface,
                     const RayCaster& rays, const VisibilitySettings& visibility,
                     const GatherSettings& gather, CullCounters& cull,
                     const OccluderCulling* occluders = nullptr);

  int band_count() const override { return bands_; }
  void evaluate(std::span<const Vec3> points, std::span<double> out) override;
  // A gather of what an object changes (visibility by an ObjectShadowCaster): emitter nodes
  // none of whose segments to the point can meet `boxes` are skipped, subtree and all, as
  // every ray to them would count as blocked.
  // Luminaires and emitter surfaces none of whose segments to the receiver can meet them are
  // dropped at once.
  // `rays` must be the caster the gather was built with.
  void only_through(const ObjectShadowCaster& rays);
  bool nothing_reaches() const {
    return luminaires_.empty() && surfaces_.empty() && natural_.part == NaturalPart::none;
  }
  std::uint64_t shadow_rays() const {
    return shadow_rays_ + counters_.shadow_rays + sky_counters_.sky_rays + sky_counters_.sun_rays;
  }

 private:
  void gather_surface(const EmitterSurfaceTree& tree, const Vec3& point, std::span<double> out);
  void gather_near_leaf(const EmitterSurfaceTree& tree, const EmitterTreeNode& leaf,
                        const Vec3& point, std::span<double> out);
  bool uniform_enough(double spread_lm_m2, double relative_size, double abs_exitance_lm_m2) const;
  // Σ M F over the parts of `top` (a node seen through one ray) whose exitance is uniform
  // enough: form factors only.
  // Nodes at least this large for their distance are partly hidden often enough (a thin
  // occluder seen edge-on, a table under a wall's view of a sun patch) that one ray to the
  // centroid would take them whole or not at all: their corners are probed too.
  static constexpr double kProbedRelativeSize = 0.1;
  static constexpr std::size_t kMaxProbedCorners = 8;
  // The fraction of probe rays from the point to a far node that nothing blocks.
  double clear_fraction(const EmitterTreeNode& node, const Vec3& point, double relative_size);
  void add_unoccluded_parts(const EmitterSurfaceTree& tree, const EmitterTreeNode& top,
                            const Vec3& point, std::span<double> out, double clear);
  void add_unoccluded_leaf(const EmitterSurfaceTree& tree, const EmitterTreeNode& leaf,
                           const Vec3& point, std::span<double> out, double clear);

  int bands_;
  Vec3 normal_;
  const RayCaster& rays_;
  VisibilitySettings visibility_;
  GatherSettings gather_;
  std::vector<const LuminaireEmitter*> luminaires_;
  std::vector<const EmitterSurfaceTree*> surfaces_;
  NaturalLight natural_;
  std::uint64_t shadow_rays_ = 0;
  VisibilityCounters counters_;
  SkyCounters sky_counters_;
  SkyViewCache::Shard* sky_view_shard_ = nullptr;  // the receiver's views, when kept
  std::vector<SkyViewPiece> sky_view_;
  std::vector<std::int32_t> stack_;
  std::vector<const EmitterTreeNode*> parts_;
  const ObjectShadowCaster* through_rays_ = nullptr;  // null: a whole gather
  Box3 receiver_box_;                                 // empty for a probe
};

}  // namespace imrad
