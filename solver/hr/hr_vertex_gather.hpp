#pragma once
// HR's final gather for display (a local pass on the link hierarchy at mesh vertices, in the
// spirit of Lischinski, Tampieri & Greenberg 1993): a link accepted on a coarse node carries F
// averaged over that node, and near a corner that node's leaves see the source far worse than the
// mean; the per-link errors, each below the oracle's threshold, add up along a leaf's ancestors.
// Here each node's surface links are re-evaluated at the node's centroid and vertices, T(y) = Σ B_S
// · F(y → S) · V_link (Lambert's point factor, the link's visibility fraction), and the irradiance
// at a point x of a leaf is Σ over the leaf and its ancestors of T interpolated linearly at x on
// the node's centroid fan. The links and radiosities of the solution are kept; only the constant F
// becomes a linear function over each receiver. A link some of whose shadow rays were blocked (V <
// 1; V = 0 too: four rays from one side of a shadow edge say nothing of the other side) is instead
// evaluated at the point itself, F and V (rays to the source's sample points): a shadow edge (a
// panel 1 cm under a ceiling) crossing a receiver is not linear over it.
#include <cstdint>
#include <span>
#include <vector>

#include "solver/hr/hr_hierarchy.hpp"
#include "solver/hr/hr_links.hpp"
#include "solver/raycast/ray_caster.hpp"

namespace imrad {

class HrLinkGather {
 public:
  // `links` sorted by receiver; per surface id: its unit normal and the slot its light is
  // credited to (-1: none); all are kept by reference. Evaluates every linked node's table
  // (in parallel).
  HrLinkGather(const HrHierarchy& hierarchy, const std::vector<HrLink>& links,
               const std::vector<Vec3>& surface_normals, const std::vector<int>& slot_of_surface,
               std::size_t slots, const RayCaster& rays, double ray_epsilon_m);

  // Adds the surface links' irradiance at x (on `leaf`, within its polygon) per band into
  // out[slot · bands + band], out.size() = slots · bands.
  void add_at(std::int32_t leaf, const Vec3& x, const Vec3& normal, std::span<double> out) const;

 private:
  const HrHierarchy& h_;
  const std::vector<HrLink>& links_;
  const std::vector<Vec3>& normals_;
  const std::vector<int>& slots_;
  const RayCaster& rays_;
  double ray_epsilon_m_;
  std::size_t width_;                         // slots · bands
  std::vector<std::size_t> partial_offsets_;  // per node: its partly visible links in partial_
  std::vector<std::size_t> partial_;
  std::vector<std::int64_t> table_;  // per node: offset into values_, -1 without links
  std::vector<double> values_;       // per linked node: (1 + vertices) × width_
};

}  // namespace imrad
