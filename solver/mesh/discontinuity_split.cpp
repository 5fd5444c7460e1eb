#include "solver/mesh/discontinuity_split.hpp"

#include <algorithm>
#include <cmath>

#include "solver/geometry/polygon_split.hpp"

namespace imrad {
namespace {

// Probes sit this far from the line, relative to the chord, within these bounds (m): close
// enough to be on the line's side of any nearby feature, far enough from the ray offsets.
constexpr double kProbeFraction = 0.05, kProbeMin_m = 2e-3, kProbeMax_m = 2e-2;

// The parameter range of a + t (b − a), t in [0, 1], inside the convex polygon (Cyrus–Beck).
bool clip_segment(const Polygon& polygon, const Vec3& normal, const Vec3& a, const Vec3& b,
                  double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const Vec3 d = b - a;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec3& p = polygon[i];
    const Vec3 inward = normal.cross(polygon[(i + 1) % polygon.size()] - p);
    const double start = inward.dot(a - p), rate = inward.dot(d);
    if (rate == 0.0) {
      if (start < 0.0) return false;
      continue;
    }
    const double t = -start / rate;
    if (rate > 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 >= t1) return false;
  }
  return true;
}

}  // namespace

std::vector<LineChord> crossing_chords(const Polygon& polygon, const Vec3& normal,
                                       const DiscontinuityLines& lines,
                                       std::span<const std::uint32_t> candidates,
                                       double min_width_m) {
  std::vector<LineChord> out;
  for (std::uint32_t index : candidates) {
    const DiscontinuityLine& line = lines[index];
    double t0 = 0.0, t1 = 0.0;
    if (!clip_segment(polygon, normal, line.a, line.b, t0, t1)) continue;
    const Vec3 d = line.b - line.a;
    const double length = (t1 - t0) * d.norm();
    if (!(length > min_width_m)) continue;
    LineChord chord{index, line.a + t0 * d, line.a + t1 * d, normal.cross(d).normalized(), length};
    double below = 0.0, above = 0.0;
    for (const Vec3& v : polygon) {
      const double s = chord.cut_normal.dot(v - chord.a);
      below = std::min(below, s);
      above = std::max(above, s);
    }
    if (above >= min_width_m && -below >= min_width_m) out.push_back(chord);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const LineChord& x, const LineChord& y) { return x.length_m > y.length_m; });
  return out;
}

std::vector<Vec3> chord_probes(const LineChord& chord, const Polygon& polygon, const Vec3& normal) {
  const Vec3 middle = 0.5 * (chord.a + chord.b);
  std::vector<Vec3> out;
  for (double side : {1.0, -1.0}) {
    double offset = std::clamp(kProbeFraction * chord.length_m, kProbeMin_m, kProbeMax_m);
    for (int attempt = 0; attempt < 6; ++attempt, offset *= 0.5) {
      const Vec3 p = middle + side * offset * chord.cut_normal;
      if (contains_point(polygon, normal, p, -1e-9 * chord.length_m)) {
        out.push_back(p);
        break;
      }
    }
  }
  return out;
}

}  // namespace imrad
