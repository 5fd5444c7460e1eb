#include "solver/shooting/residues.hpp"

#include <tbb/parallel_for.h>

#include <array>
#include <cmath>

#include "solver/mesh/union_mesh.hpp"

namespace imrad {

namespace {

// The union leaf's ρ|IM − RM| and ρ(IM − RM), vertex means times area (the rule of
// for_each_union_leaf with flux-corrected values), from `values` = [mesh][vertex][band].
void add_leaf(const Polygon& polygon, std::span<const double> values,
              const std::vector<double>& rho, const std::vector<double>& weights,
              ResidualFlux& out) {
  const std::size_t nv = polygon.size();
  const std::size_t nb = weights.size();
  double abs_sum = 0.0, signed_sum = 0.0;
  for (std::size_t v = 0; v < nv; ++v)
    for (std::size_t b = 0; b < nb; ++b) {
      const double d = values[(0 * nv + v) * nb + b] - values[(1 * nv + v) * nb + b];
      abs_sum += weights[b] * rho[b] * std::abs(d);
      signed_sum += weights[b] * rho[b] * d;
    }
  const double area = polygon_area(polygon);
  out.absolute_lm += area * abs_sum / static_cast<double>(nv);
  out.signed_lm += area * signed_sum / static_cast<double>(nv);
}

ResidualFlux residual_flux_by_union(const InteractionMesh& im, const InteractionMesh& rm,
                                    const ReceiverSurface& receiver,
                                    const std::vector<double>& weights) {
  ResidualFlux out;
  for_each_union_leaf(
      receiver.pieces, receiver.normal, {&im, &rm}, static_cast<int>(weights.size()),
      [&](const UnionLeaf& leaf) {
        add_leaf(leaf.polygon, leaf.values, receiver.reflectance, weights, out);
      },
      true);
  return out;
}

// IM and RM walked together, without building their union: where both trees split by one
// rule (no discontinuity of their own), a union node is a node of the tree(s) that reach it, and
// where a tree stops its leaf is interpolated at the deeper tree's vertices (what
// for_each_union_leaf gives, 20× faster).
struct PairWalk {
  std::array<const InteractionMesh*, 2> meshes;
  const std::vector<double>& rho;
  const std::vector<double>& weights;
  ResidualFlux out;
  Polygon polygon;
  std::vector<double> values, band_values;
  bool apart = false;  // the trees split some node differently: walk their overlay instead

  bool split_alike(const std::array<std::size_t, 2>& node) const {
    for (std::size_t side = 0; side < 2; ++side) {
      const auto a = meshes[0]->node_vertex_ids(
          static_cast<std::size_t>(meshes[0]->node(node[0]).first_child) + side);
      const auto b = meshes[1]->node_vertex_ids(
          static_cast<std::size_t>(meshes[1]->node(node[1]).first_child) + side);
      if (a.size() != b.size()) return false;
      for (std::size_t v = 0; v < a.size(); ++v)
        if (meshes[0]->vertex_position(a[v]) != meshes[1]->vertex_position(b[v])) return false;
    }
    return true;
  }

  void visit(std::array<std::size_t, 2> node, std::array<bool, 2> exact) {
    if (apart) return;
    std::array<bool, 2> split{};
    for (int k = 0; k < 2; ++k) split[k] = exact[k] && meshes[k]->node(node[k]).first_child >= 0;
    if (split[0] && split[1] && !split_alike(node)) {
      apart = true;
      return;
    }
    if (split[0] || split[1]) {
      for (std::size_t side = 0; side < 2; ++side) {
        std::array<std::size_t, 2> child = node;
        std::array<bool, 2> child_exact = exact;
        for (int k = 0; k < 2; ++k) {
          if (split[k])
            child[k] = static_cast<std::size_t>(meshes[k]->node(node[k]).first_child) + side;
          else
            child_exact[k] = false;
        }
        visit(child, child_exact);
      }
      return;
    }
    // A union leaf: its polygon is the node of a tree that reaches it.
    const int owner = exact[0] ? 0 : 1;
    const auto ids = meshes[owner]->node_vertex_ids(node[owner]);
    polygon.clear();
    for (std::int32_t id : ids) polygon.push_back(meshes[owner]->vertex_position(id));
    const std::size_t nv = polygon.size(), nb = weights.size();
    values.assign(2 * nv * nb, 0.0);
    band_values.resize(nb);
    for (int k = 0; k < 2; ++k) {
      const InteractionMesh& m = *meshes[k];
      const double factor = static_cast<double>(m.node(node[k]).flux_correction);
      const auto own = m.node_vertex_ids(node[k]);
      for (std::size_t v = 0; v < nv; ++v) {
        if (exact[k] && own.size() == nv) {
          const auto stored = m.vertex_values(own[v]);
          for (std::size_t b = 0; b < nb; ++b) band_values[b] = static_cast<double>(stored[b]);
        } else {
          m.interpolate(node[k], polygon[v], band_values);
        }
        for (std::size_t b = 0; b < nb; ++b)
          values[(static_cast<std::size_t>(k) * nv + v) * nb + b] = factor * band_values[b];
      }
    }
    add_leaf(polygon, values, rho, weights, out);
  }
};

}  // namespace

double weighted_flux_lm(const InteractionMesh& mesh, const std::vector<double>& band_factors,
                        const std::vector<double>& weights) {
  std::vector<double> flux(static_cast<std::size_t>(mesh.band_count()));
  mesh.integrate(flux);
  double lm = 0.0;
  for (std::size_t b = 0; b < flux.size(); ++b) lm += weights[b] * band_factors[b] * flux[b];
  return lm;
}

ResidualFlux residual_flux(const InteractionMesh* im, const InteractionMesh* rm,
                           const ReceiverSurface& receiver, const std::vector<double>& weights) {
  ResidualFlux out;
  if (!receiver.reflects() || (im == nullptr && rm == nullptr)) return out;
  if (rm == nullptr || im == nullptr) {
    // One side is zero: ∫|IM| = ∫IM, exactly (illuminance is never negative).
    const double lm = weighted_flux_lm(im ? *im : *rm, receiver.reflectance, weights);
    out.absolute_lm = lm;
    out.signed_lm = im ? lm : -lm;
    return out;
  }
  if (im->root_count() != rm->root_count()) {
    // Not two meshes of one surface (never in a solve): the general union of the trees.
    return residual_flux_by_union(*im, *rm, receiver, weights);
  }
  PairWalk walk{{im, rm}, receiver.reflectance, weights, {}, {}, {}, {}};
  for (std::size_t root = 0; root < im->root_count(); ++root)
    walk.visit({root, root}, {true, true});
  return walk.apart ? residual_flux_by_union(*im, *rm, receiver, weights) : walk.out;
}

namespace {

void refresh(ImState& state, bool all, int emitter, int receivers_of) {
  const auto& weights = state.prepared().photopic_weights();
  const auto& receivers = state.prepared().receivers();
  tbb::parallel_for(std::size_t{0}, receivers.size(), [&](std::size_t i) {
    const ReceiverSurface& r = receivers[i];
    for (std::size_t e = 0; e < state.layer_count(); ++e) {
      const int ei = static_cast<int>(e);
      if (!all && ei != emitter && r.layer != receivers_of) continue;
      state.set_residue(ei, r.surface_id,
                        r.active()
                            ? residual_flux(state.mesh(ei, r.surface_id),
                                            state.residual_mesh(ei, r.surface_id), r, weights)
                                  .absolute_lm
                            : 0.0);
    }
  });
}

}  // namespace

void refresh_residues(ImState& state, int emitter, int receivers_of) {
  refresh(state, false, emitter, receivers_of);
}
void refresh_all_residues(ImState& state) {
  refresh(state, true, -1, -1);
}

}  // namespace imrad
