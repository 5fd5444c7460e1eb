#include "solver/hr/hr_vertex_gather.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>

#include "solver/kernels/polygon_form_factor.hpp"

namespace imrad {
namespace {
// Table points sit this fraction of the way from a vertex to the centroid: a vertex on a
// source's edge line is a singular point of F.
constexpr double kVertexInset = 1e-3;

// The fraction of shadow rays from y to the source's centroid and its vertices pulled halfway
// in that get through.
double point_visibility(const Vec3& y, const HrNode& source, const RayCaster& rays,
                        double ray_epsilon_m) {
  std::vector<ShadowRay> batch;
  const auto add = [&](const Vec3& q) {
    const Vec3 d = q - y;
    const double length = d.norm();
    if (length <= 2.0 * ray_epsilon_m) return;
    const double eps = ray_epsilon_m / length;
    batch.push_back(ShadowRay{y, d, eps, 1.0 - eps});
  };
  add(source.centroid);
  for (const Vec3& v : source.polygon) add(source.centroid + 0.5 * (v - source.centroid));
  if (batch.empty()) return 1.0;
  std::vector<std::uint8_t> blocked(batch.size());
  rays.occluded(batch, blocked);
  const auto open = static_cast<double>(std::count(blocked.begin(), blocked.end(), 0));
  return open / static_cast<double>(batch.size());
}
}  // namespace

HrLinkGather::HrLinkGather(const HrHierarchy& hierarchy, const std::vector<HrLink>& links,
                           const std::vector<Vec3>& surface_normals,
                           const std::vector<int>& slot_of_surface, std::size_t slots,
                           const RayCaster& rays, double ray_epsilon_m)
    : h_(hierarchy),
      links_(links),
      normals_(surface_normals),
      slots_(slot_of_surface),
      rays_(rays),
      ray_epsilon_m_(ray_epsilon_m),
      width_(slots * static_cast<std::size_t>(hierarchy.bands())) {
  const auto nb = static_cast<std::size_t>(h_.bands());
  std::vector<std::size_t> offsets(h_.size() + 1, 0);
  for (const HrLink& l : links) ++offsets[static_cast<std::size_t>(l.receiver) + 1];
  for (std::size_t i = 0; i < h_.size(); ++i) offsets[i + 1] += offsets[i];
  partial_offsets_.assign(h_.size() + 1, 0);
  for (std::size_t n = 0; n < h_.size(); ++n) {
    for (std::size_t k = offsets[n]; k < offsets[n + 1]; ++k)
      if (links[k].visibility < 1.0f) partial_.push_back(k);
    partial_offsets_[n + 1] = partial_.size();
  }
  table_.assign(h_.size(), -1);
  std::size_t size = 0;
  for (std::size_t n = 0; n < h_.size(); ++n)
    if (offsets[n + 1] > offsets[n]) {
      table_[n] = static_cast<std::int64_t>(size);
      size += (1 + h_.node(static_cast<std::int32_t>(n)).polygon.size()) * width_;
    }
  values_.assign(size, 0.0);
  tbb::parallel_for(std::size_t{0}, h_.size(), [&](std::size_t n) {
    if (table_[n] < 0) return;
    const HrNode& node = h_.node(static_cast<std::int32_t>(n));
    const Vec3& normal = surface_normals[static_cast<std::size_t>(node.surface)];
    double* out = values_.data() + table_[n];
    for (std::size_t p = 0; p <= node.polygon.size(); ++p, out += width_) {
      const Vec3 y =
          p == 0 ? node.centroid
                 : node.polygon[p - 1] + kVertexInset * (node.centroid - node.polygon[p - 1]);
      for (std::size_t k = offsets[n]; k < offsets[n + 1]; ++k) {
        const HrLink& link = links[k];
        const HrNode& source = h_.node(link.source);
        const auto surface = static_cast<std::size_t>(source.surface);
        const int slot = slot_of_surface[surface];
        if (slot < 0) continue;
        if ((y - source.centroid).dot(surface_normals[surface]) <= 0.0)
          continue;  // behind the source
        // E = B · F · V, Lambert's formula at y.
        if (link.visibility < 1.0f) continue;  // (partly) blocked: evaluated at the point (add_at)
        const double t = point_polygon_form_factor(y, normal, source.polygon);
        const auto b = h_.radiosity(link.source);
        for (std::size_t i = 0; i < nb; ++i)
          out[static_cast<std::size_t>(slot) * nb + i] += t * b[i];
      }
    }
  });
}

void HrLinkGather::add_at(std::int32_t leaf, const Vec3& x, const Vec3& normal,
                          std::span<double> out) const {
  const auto nb = static_cast<std::size_t>(h_.bands());
  const Vec3 y = x + kVertexInset * (h_.node(leaf).centroid - x);
  for (std::int32_t a = leaf; a >= 0; a = h_.node(a).parent) {
    for (std::size_t p = partial_offsets_[static_cast<std::size_t>(a)];
         p < partial_offsets_[static_cast<std::size_t>(a) + 1]; ++p) {
      const HrLink& link = links_[partial_[p]];
      const HrNode& source = h_.node(link.source);
      const auto surface = static_cast<std::size_t>(source.surface);
      const int slot = slots_[surface];
      if (slot < 0 || (y - source.centroid).dot(normals_[surface]) <= 0.0) continue;
      const double f = point_polygon_form_factor(y, normal, source.polygon);
      if (!(f > 0.0)) continue;
      const double t =
          f * point_visibility(y, source, rays_, ray_epsilon_m_);  // E = B · F · V at y
      const auto b = h_.radiosity(link.source);
      for (std::size_t i = 0; i < nb; ++i) out[static_cast<std::size_t>(slot) * nb + i] += t * b[i];
    }
    const std::int64_t table = table_[static_cast<std::size_t>(a)];
    if (table < 0) continue;
    const HrNode& node = h_.node(a);
    const std::size_t n = node.polygon.size();
    // The centroid-fan triangle (c, v_i, v_i+1) holding x: the one whose smallest barycentric
    // weight is largest (exactly one has all weights ≥ 0 up to rounding).
    std::size_t best = 0;
    double best_min = -std::numeric_limits<double>::infinity(), wb = 0.0, wc = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 e1 = node.polygon[i] - node.centroid,
                 e2 = node.polygon[(i + 1) % n] - node.centroid;
      const Vec3 d = x - node.centroid;
      const double area2 = e1.cross(e2).dot(normal);
      if (area2 == 0.0) continue;
      const double u = d.cross(e2).dot(normal) / area2, v = e1.cross(d).dot(normal) / area2;
      const double smallest = std::min({u, v, 1.0 - u - v});
      if (smallest > best_min) best_min = smallest, best = i, wb = u, wc = v;
    }
    const double* t = values_.data() + table;
    const double* tb = t + (1 + best) * width_;
    const double* tc = t + (1 + (best + 1) % n) * width_;
    for (std::size_t j = 0; j < width_; ++j)
      out[j] += (1.0 - wb - wc) * t[j] + wb * tb[j] + wc * tc[j];
  }
}

}  // namespace imrad
