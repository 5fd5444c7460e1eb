#include "solver/shooting/emitter_tree.hpp"

#include <algorithm>

#include "solver/mesh/union_mesh.hpp"

namespace imrad {
namespace {

// Meshes [0, positive) add, the rest subtract.
EmitterSurfaceTree build_tree(int surface_id, const Vec3& normal,
                              const std::vector<Polygon>& pieces,
                              const std::vector<const InteractionMesh*>& meshes,
                              std::size_t positive, const std::vector<double>& reflectance,
                              const std::vector<double>& emitted_exitance,
                              const std::vector<double>& weights, DeltaPart part) {
  const int bands = static_cast<int>(weights.size());
  const auto nb = static_cast<std::size_t>(bands);
  const UnionTree tree = build_union_tree(pieces, normal, meshes, bands, true);

  EmitterSurfaceTree out;
  out.surface_id = surface_id;
  out.normal = normal;
  out.pieces = pieces;
  for (double m : emitted_exitance) out.luminous = out.luminous || m > 0.0;
  out.root_count = tree.root_count;
  out.nodes.resize(tree.nodes.size());
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const UnionNode& u = tree.nodes[i];
    EmitterTreeNode& e = out.nodes[i];
    e.polygon = u.polygon;
    e.centroid = polygon_centroid(u.polygon);
    e.diameter_m = polygon_diameter(u.polygon);
    e.area_m2 = polygon_area(u.polygon);
    e.first_child = u.first_child;
    e.exitance_bands.assign(nb, 0.0);
  }
  // Leaves: exitance at the vertices M = ρ E + M_e, averaged (exact mean of the linear
  // reconstruction on triangles and parallelograms). Parents: area-weighted mean of children,
  // filled bottom-up (children always follow their parent in the array).
  std::vector<double> e_bands(nb);
  for (std::size_t i = tree.nodes.size(); i-- > 0;) {
    const UnionNode& u = tree.nodes[i];
    EmitterTreeNode& e = out.nodes[i];
    if (u.first_child < 0) {
      const std::size_t nv = u.polygon.size();
      e.vertex_exitance_bands.assign(nv * nb, 0.0);
      for (std::size_t v = 0; v < nv; ++v) {
        std::fill(e_bands.begin(), e_bands.end(), 0.0);
        for (std::size_t k = 0; k < tree.mesh_count && !u.values.empty(); ++k)
          for (std::size_t b = 0; b < nb; ++b)
            e_bands[b] += (k < positive ? 1.0 : -1.0) * u.values[(k * nv + v) * nb + b];
        // |M| band by band: a change of spectrum at the same lumens is photometrically
        // near zero while each band changes.
        double vertex_abs_lux = 0.0, vertex_lux = 0.0;
        for (std::size_t b = 0; b < nb; ++b) {
          double m = reflectance[b] * e_bands[b] + emitted_exitance[b];
          if (part == DeltaPart::positive) m = std::max(m, 0.0);
          if (part == DeltaPart::negative) m = std::min(m, 0.0);
          e.vertex_exitance_bands[v * nb + b] = m;
          e.exitance_bands[b] += m / static_cast<double>(nv);
          vertex_abs_lux += weights[b] * std::abs(m);
          vertex_lux += weights[b] * m;
        }
        e.abs_exitance_lm_m2 += vertex_abs_lux / static_cast<double>(nv);
        e.min_exitance_lm_m2 = v == 0 ? vertex_lux : std::min(e.min_exitance_lm_m2, vertex_lux);
        e.max_exitance_lm_m2 = v == 0 ? vertex_lux : std::max(e.max_exitance_lm_m2, vertex_lux);
      }
    } else {
      const auto& a = out.nodes[static_cast<std::size_t>(u.first_child)];
      const auto& c = out.nodes[static_cast<std::size_t>(u.first_child + 1)];
      const double area = a.area_m2 + c.area_m2;
      for (std::size_t b = 0; b < nb; ++b)
        e.exitance_bands[b] =
            area > 0.0 ? (a.exitance_bands[b] * a.area_m2 + c.exitance_bands[b] * c.area_m2) / area
                       : 0.0;
      e.abs_exitance_lm_m2 =
          area > 0.0 ? (a.abs_exitance_lm_m2 * a.area_m2 + c.abs_exitance_lm_m2 * c.area_m2) / area
                     : 0.0;
      e.min_exitance_lm_m2 = std::min(a.min_exitance_lm_m2, c.min_exitance_lm_m2);
      e.max_exitance_lm_m2 = std::max(a.max_exitance_lm_m2, c.max_exitance_lm_m2);
    }
    for (std::size_t b = 0; b < nb; ++b) e.exitance_lm_m2 += weights[b] * e.exitance_bands[b];
  }
  out.flux_bands.assign(nb, 0.0);
  for (std::size_t r = 0; r < out.root_count; ++r)
    for (std::size_t b = 0; b < nb; ++b)
      out.flux_bands[b] += out.nodes[r].exitance_bands[b] * out.nodes[r].area_m2;
  for (std::size_t b = 0; b < nb; ++b) out.flux_lm += weights[b] * out.flux_bands[b];
  for (std::size_t r = 0; r < out.root_count; ++r)
    out.abs_flux_lm += out.nodes[r].abs_exitance_lm_m2 * out.nodes[r].area_m2;
  out.signed_exitance = positive < meshes.size();
  return out;
}

}  // namespace

EmitterSurfaceTree build_emitter_tree(int surface_id, const Vec3& normal,
                                      const std::vector<Polygon>& pieces,
                                      const std::vector<const InteractionMesh*>& incoming,
                                      const std::vector<double>& reflectance,
                                      const std::vector<double>& emitted_exitance,
                                      const std::vector<double>& weights) {
  return build_tree(surface_id, normal, pieces, incoming, incoming.size(), reflectance,
                    emitted_exitance, weights, DeltaPart::whole);
}

EmitterSurfaceTree build_emitter_delta_tree(int surface_id, const Vec3& normal,
                                            const std::vector<Polygon>& pieces,
                                            const std::vector<const InteractionMesh*>& incoming,
                                            const std::vector<const InteractionMesh*>& residual,
                                            const std::vector<double>& reflectance,
                                            const std::vector<double>& weights, DeltaPart part) {
  std::vector<const InteractionMesh*> meshes = incoming;
  meshes.insert(meshes.end(), residual.begin(), residual.end());
  const std::vector<double> no_emission(weights.size(), 0.0);
  return build_tree(surface_id, normal, pieces, meshes, incoming.size(), reflectance, no_emission,
                    weights, part);
}

void scale_exitance(EmitterSurfaceTree& tree, double factor) {
  for (EmitterTreeNode& n : tree.nodes) {
    for (double& v : n.exitance_bands) v *= factor;
    for (double& v : n.vertex_exitance_bands) v *= factor;
    n.exitance_lm_m2 *= factor;
    n.abs_exitance_lm_m2 *= std::abs(factor);
    n.min_exitance_lm_m2 *= factor;
    n.max_exitance_lm_m2 *= factor;
    if (factor < 0.0) std::swap(n.min_exitance_lm_m2, n.max_exitance_lm_m2);
  }
  for (double& v : tree.flux_bands) v *= factor;
  tree.flux_lm *= factor;
  tree.abs_flux_lm *= std::abs(factor);
}

}  // namespace imrad
