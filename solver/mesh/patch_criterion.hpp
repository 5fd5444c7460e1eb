#pragma once
// The paper's refinement criterion on one patch (§2.2): extra sample points by area, the
// illuminance computed there and compared with its linear interpolation from the patch's
// corners; the mesh being built and the counters it adds to. The mesh builder derives from it.
#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <vector>

#include "solver/mesh/candidate_samples.hpp"
#include "solver/mesh/mesh_builder.hpp"

namespace imrad {

struct PatchSample {
  Vec3 position;
  double lux;  // photometric value computed directly
};

class PatchCriterion {
 protected:
  PatchCriterion(const Vec3& normal, PointIlluminance& source, const RefinementSettings& settings,
                 MeshBuildCounters& counters)
      : normal_(normal),
        source_(source),
        settings_(settings),
        counters_(counters),
        bands_(source.band_count()),
        mesh_(bands_, normal) {}

  double photometric(std::span<const double> bands) const {
    double lux = 0.0;
    for (int b = 0; b < bands_; ++b)
      lux += settings_.photopic_weights[static_cast<std::size_t>(b)] *
             bands[static_cast<std::size_t>(b)];
    return lux;
  }

  int target_samples(double area_m2) const {
    const double d = settings_.min_sample_distance_m;
    // About one sample per (2d)² of patch area, at least one, at most the cap (paper: the
    // number of additional points depends on the patch's area).
    const double wanted = std::ceil(area_m2 / (4.0 * d * d));
    return static_cast<int>(std::clamp(wanted, 1.0, double(settings_.max_samples_per_patch)));
  }

  void add_samples(const Polygon& polygon, std::int32_t node, std::vector<PatchSample>& samples) {
    const int target = target_samples(polygon_area(polygon));
    if (static_cast<int>(samples.size()) >= target) return;
    const double d2 = settings_.min_sample_distance_m * settings_.min_sample_distance_m;
    std::vector<Vec3> accepted;
    const auto ids = mesh_.node_vertex_ids(static_cast<std::size_t>(node));
    for (const Vec3& candidate : candidate_samples(polygon, normal_, 6 * target + 16)) {
      if (static_cast<int>(samples.size() + accepted.size()) >= target) break;
      bool far_enough = true;
      for (std::int32_t v : ids)
        if ((mesh_.vertex_position(v) - candidate).squaredNorm() < d2) far_enough = false;
      for (const PatchSample& s : samples)
        if (far_enough && (s.position - candidate).squaredNorm() < d2) far_enough = false;
      for (const Vec3& a : accepted)
        if (far_enough && (a - candidate).squaredNorm() < d2) far_enough = false;
      if (far_enough) accepted.push_back(candidate);
    }
    evaluate_samples(accepted, samples);
  }

  // The illuminance computed at `points`, appended to `samples`.
  void evaluate_samples(std::span<const Vec3> points, std::vector<PatchSample>& samples) {
    if (points.empty()) return;
    std::vector<double> values(points.size() * static_cast<std::size_t>(bands_));
    source_.evaluate(points, values);
    counters_.evaluations += points.size();
    counters_.sample_points += points.size();
    mesh_.add_sample_points(points.size());
    for (std::size_t k = 0; k < points.size(); ++k)
      samples.push_back(PatchSample{
          points[k],
          photometric(std::span<const double>(values.data() + k * static_cast<std::size_t>(bands_),
                                              static_cast<std::size_t>(bands_)))});
  }

  // Penumbra refinement's two points, where a bend between the spaced samples shows first:
  // the midpoint of the longest edge (the vertex a split adds), inset as vertices are, and the
  // centroid.
  void add_fine_samples(const Polygon& polygon, std::vector<PatchSample>& samples) {
    std::size_t longest = 0;
    double longest_m2 = -1.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const double l2 = (polygon[(i + 1) % polygon.size()] - polygon[i]).squaredNorm();
      if (l2 > longest_m2) {
        longest_m2 = l2;
        longest = i;
      }
    }
    const Vec3 centre = polygon_centroid(polygon);
    const Vec3 midpoint = 0.5 * (polygon[longest] + polygon[(longest + 1) % polygon.size()]);
    const Vec3 inward = centre - midpoint;
    const double length = inward.norm();
    const std::array<Vec3, 2> points = {
        length > 0.0
            ? Vec3(midpoint + std::min(settings_.vertex_inset_m, 0.5 * length) * inward / length)
            : midpoint,
        centre};
    evaluate_samples(points, samples);
  }

  double node_max_lux(std::int32_t node, const std::vector<PatchSample>& samples) const {
    double max_lux = 0.0;
    for (std::int32_t v : mesh_.node_vertex_ids(static_cast<std::size_t>(node))) {
      const auto values = mesh_.vertex_values(v);
      double lux = 0.0;
      for (int b = 0; b < bands_; ++b)
        lux += settings_.photopic_weights[static_cast<std::size_t>(b)] *
               static_cast<double>(values[static_cast<std::size_t>(b)]);
      max_lux = std::max(max_lux, std::abs(lux));
    }
    for (const PatchSample& s : samples) max_lux = std::max(max_lux, std::abs(s.lux));
    return max_lux;
  }

  // Whether every band at the node's vertices has the sign of the photometric field.
  bool bands_share_sign(std::int32_t node, bool positive) const {
    for (std::int32_t v : mesh_.node_vertex_ids(static_cast<std::size_t>(node)))
      for (float value : mesh_.vertex_values(v))
        if (positive ? value < 0.0f : value > 0.0f) return false;
    return true;
  }

  // The linearity test of §2.2: |E_C − E_I| ≤ ε · E_C at every sample (|E_C|, and the
  // absolute floor, for a signed change). On success the samples also give the leaf's flux
  // correction (Σ E_C / Σ E_I).
  bool is_linear(std::int32_t node, const std::vector<PatchSample>& samples, double floor_lux) {
    std::vector<double> interpolated(static_cast<std::size_t>(bands_));
    double sum_computed = 0.0, sum_interpolated = 0.0;
    bool own_scale = true;  // every sample was tested against its own value, not a floor
    for (const PatchSample& s : samples) {
      mesh_.interpolate(static_cast<std::size_t>(node), s.position, interpolated);
      const double ei = photometric(interpolated);
      const double floor = std::max(floor_lux, settings_.absolute_floor_lux);
      const double scale = std::max(std::abs(s.lux), floor);
      if (std::abs(s.lux - ei) > settings_.relative_error * scale) return false;
      own_scale = own_scale && std::abs(s.lux) >= floor;
      sum_computed += s.lux;
      sum_interpolated += ei;
    }
    // The ratio corrects the curvature of a field of one sign (a change's mesh may be negative
    // throughout). In several bands it is photometric, so it is taken only where every band
    // has the sum's sign and every sample was tested against its own value: where a floor
    // loosened the test (a delta shot's ΔIM, small against IM) a spectrum change stayed 2–3%
    // off scratch in each band. In one band it is kept there too: without it the
    // daylit office's changes came out 0.10–0.27% RMS from scratch, not 0.05–0.18% (measured).
    if ((own_scale || bands_ == 1) && sum_interpolated != 0.0 &&
        sum_computed / sum_interpolated > 0.0 && bands_share_sign(node, sum_computed > 0.0))
      mesh_.set_flux_correction(node, std::clamp(sum_computed / sum_interpolated, 0.5, 2.0));
    return true;
  }

  // |E_C − E_I| of one sample over what the criterion allows there (> 1: the test fails).
  double sample_error(std::int32_t node, const PatchSample& s, double floor_lux) const {
    std::vector<double> interpolated(static_cast<std::size_t>(bands_));
    mesh_.interpolate(static_cast<std::size_t>(node), s.position, interpolated);
    const double floor = std::max(floor_lux, settings_.absolute_floor_lux);
    const double allowed = settings_.relative_error * std::max(std::abs(s.lux), floor);
    const double difference = std::abs(s.lux - photometric(interpolated));
    return allowed > 0.0 ? difference / allowed : (difference > 0.0 ? 2.0 : 0.0);
  }

  Vec3 normal_;
  PointIlluminance& source_;
  const RefinementSettings& settings_;
  MeshBuildCounters& counters_;
  int bands_;
  InteractionMesh mesh_;
};

}  // namespace imrad
