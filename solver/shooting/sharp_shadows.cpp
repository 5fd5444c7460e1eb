#include "solver/shooting/sharp_shadows.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include "solver/mesh/vertex_key.hpp"

namespace imrad {
namespace {

// Points along an edge whose rays tell whether the source lights it.
constexpr std::array<double, 5> kEdgeSamples = {0.1, 0.3, 0.5, 0.7, 0.9};

// An edge of the scene's surfaces with the normals of the faces that share it.
struct SceneEdge {
  Vec3 a, b;
  std::vector<Vec3> face_normals;
  Vec3 on_face = Vec3::Zero();  // a point of the (first) face
};

struct EdgeKey {
  VertexKey p, q;
  bool operator==(const EdgeKey&) const = default;
};
struct EdgeKeyHash {
  std::size_t operator()(const EdgeKey& k) const {
    return VertexKeyHash{}(k.p) * 31u ^ VertexKeyHash {}(k.q);
  }
};

bool before(const VertexKey& x, const VertexKey& y) {
  return std::tie(x.x, x.y, x.z) < std::tie(y.x, y.y, y.z);
}

std::vector<SceneEdge> scene_edges(const std::vector<ReceiverSurface>& receivers) {
  std::unordered_map<EdgeKey, std::size_t, EdgeKeyHash> index;
  std::vector<SceneEdge> edges;
  for (const ReceiverSurface& r : receivers) {
    if (!r.active()) continue;
    for (const Polygon& piece : r.pieces)
      for (std::size_t i = 0; i < piece.size(); ++i) {
        const Vec3& a = piece[i];
        const Vec3& b = piece[(i + 1) % piece.size()];
        VertexKey ka = vertex_key(a), kb = vertex_key(b);
        if (ka == kb) continue;
        if (before(kb, ka)) std::swap(ka, kb);
        const auto [it, fresh] = index.emplace(EdgeKey{ka, kb}, edges.size());
        if (fresh) edges.push_back(SceneEdge{a, b, {}, polygon_centroid(piece)});
        edges[it->second].face_normals.push_back(r.normal);
      }
  }
  return edges;
}

// Whether the edge outlines the surfaces as seen along `towards(point)` (from a point source,
// or towards the sun): an open edge, or one between a face turned to the source and one not.
template <typename Towards>
bool silhouette(const SceneEdge& e, const Towards& towards) {
  if (e.face_normals.size() == 1) return true;
  const Vec3 middle = 0.5 * (e.a + e.b);
  const Vec3 to_source = towards(middle);
  int front = 0, back = 0;
  for (const Vec3& n : e.face_normals) {
    const double c = n.dot(to_source);
    if (c > 1e-9)
      ++front;
    else if (c < -1e-9)
      ++back;
    else
      return true;  // edge-on
  }
  return front > 0 && back > 0;
}

// The part of segment [a, b] inside an axis-aligned box (slabs), false when none.
bool clip_to_box(Vec3& a, Vec3& b, const Vec3& lo, const Vec3& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Vec3 d = b - a;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double u = (lo[k] - a[k]) / d[k], v = (hi[k] - a[k]) / d[k];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    if (t0 > t1) return false;
  }
  const Vec3 start = a + t0 * d;
  b = a + t1 * d;
  a = start;
  return true;
}

struct Plane {
  Vec3 normal;
  Vec3 point;
  Vec3 lo, hi;  // the receiver's box, a little enlarged
  double height(const Vec3& x) const { return normal.dot(x - point); }
};

// Clips edge [a, b] to heights in [lo, hi] above the plane; false when nothing is left.
bool clip_heights(const Plane& plane, Vec3& a, Vec3& b, double lo, double hi) {
  const double ha = plane.height(a), hb = plane.height(b);
  double t0 = 0.0, t1 = 1.0;
  for (const auto& [bound, sign] : {std::pair{lo, 1.0}, std::pair{hi, -1.0}}) {
    const double fa = sign * (ha - bound), fb = sign * (hb - bound);
    if (fa < 0.0 && fb < 0.0) return false;
    if (fa < 0.0) t0 = std::max(t0, fa / (fa - fb));
    if (fb < 0.0) t1 = std::min(t1, fa / (fa - fb));
  }
  if (t0 >= t1) return false;
  const Vec3 d = b - a;
  const Vec3 start = a + t0 * d;
  b = a + t1 * d;
  a = start;
  return true;
}

void add_line(const Plane& plane, Vec3 a, Vec3 b, bool jump, DiscontinuityLines& out) {
  if (!clip_to_box(a, b, plane.lo, plane.hi) || (b - a).squaredNorm() <= 0.0) return;
  out.push_back(DiscontinuityLine{a, b, jump});
}

}  // namespace

SharpShadows::SharpShadows(const EmitterSet& sources, const PreparedScene& scene) {
  if (scene.settings().discontinuity_meshing != "on") return;
  const bool sun = sources.natural.part == NaturalPart::sun && sources.natural.sky != nullptr &&
                   sources.natural.sky->has_sun();
  if (sources.luminaires.empty() && !sun) return;
  const double epsilon = scene.visibility().ray_epsilon_m;
  plane_tolerance_m_ = 10.0 * epsilon;
  const std::vector<SceneEdge> edges = scene_edges(scene.receivers());
  const auto lit = [&](const SceneEdge& e, const auto& ray_to_source) {
    std::vector<ShadowRay> rays;
    for (double t : kEdgeSamples) rays.push_back(ray_to_source(e.a + t * (e.b - e.a)));
    std::vector<std::uint8_t> blocked(rays.size());
    scene.rays().occluded(rays, blocked);
    rays_ += rays.size();
    return std::find(blocked.begin(), blocked.end(), 0) != blocked.end();
  };
  for (const LuminaireEmitter* l : sources.luminaires) {
    PointSource source{l->luminaire.position, {}};
    const auto towards = [&](const Vec3& x) { return Vec3(source.position - x); };
    const auto ray = [&](const Vec3& x) {
      const Vec3 d = x - source.position;
      const double length = d.norm();
      return ShadowRay{source.position, d, epsilon / length, 1.0 - epsilon / length};
    };
    for (const SceneEdge& e : edges)
      if (silhouette(e, towards) && lit(e, ray)) source.edges.push_back(Edge{e.a, e.b});
    points_.push_back(std::move(source));
  }
  if (sun) {
    sun_.direction = sources.natural.sky->sun_direction();
    const auto towards = [&](const Vec3&) { return sun_.direction; };
    const double far = 100.0 * scene.scene_diameter_m();
    const auto ray = [&](const Vec3& x) { return ShadowRay{x, sun_.direction, epsilon, far}; };
    for (const SceneEdge& e : edges)
      if (silhouette(e, towards) && lit(e, ray)) sun_.edges.push_back(Edge{e.a, e.b});
  }
}

DiscontinuityLines SharpShadows::lines_on(const ReceiverSurface& receiver) const {
  DiscontinuityLines out;
  if (empty() || receiver.pieces.empty()) return out;
  Plane plane{receiver.normal, receiver.pieces.front().front(), Vec3::Constant(1e300),
              Vec3::Constant(-1e300)};
  for (const Polygon& piece : receiver.pieces)
    for (const Vec3& v : piece) {
      plane.lo = plane.lo.cwiseMin(v);
      plane.hi = plane.hi.cwiseMax(v);
    }
  plane.lo -= Vec3::Constant(plane_tolerance_m_);
  plane.hi += Vec3::Constant(plane_tolerance_m_);
  for (const PointSource& s : points_) {
    const double source_height = plane.height(s.position);
    if (source_height <= plane_tolerance_m_) continue;
    const Vec3 box_lo = plane.lo.cwiseMin(s.position), box_hi = plane.hi.cwiseMax(s.position);
    for (const Edge& e : s.edges) {
      // Only an edge in the hull of the source and the receiver can shade it.
      if ((e.a.cwiseMax(e.b).array() < box_lo.array()).any() ||
          (e.a.cwiseMin(e.b).array() > box_hi.array()).any())
        continue;
      Vec3 a = e.a, b = e.b;
      if (!clip_heights(plane, a, b, plane_tolerance_m_, source_height * (1.0 - 1e-4))) continue;
      const auto project = [&](const Vec3& x) {
        return Vec3(s.position +
                    (x - s.position) * source_height / (source_height - plane.height(x)));
      };
      add_line(plane, project(a), project(b), true, out);
    }
  }
  if (!sun_.edges.empty() && receiver.normal.dot(sun_.direction) > 1e-6) {
    const double tan_radius = std::tan(kSunAngularRadiusDeg * std::numbers::pi / 180.0);
    for (const Edge& e : sun_.edges) {
      Vec3 a = e.a, b = e.b;
      if (!clip_heights(plane, a, b, plane_tolerance_m_, 1e300)) continue;
      Vec3 across = sun_.direction.cross(b - a);
      const double across_norm = across.norm();
      std::vector<Vec3> directions{sun_.direction};
      if (across_norm > 1e-9 * (b - a).norm()) {
        across /= across_norm;
        directions.push_back((sun_.direction + tan_radius * across).normalized());
        directions.push_back((sun_.direction - tan_radius * across).normalized());
      }
      for (const Vec3& d : directions) {
        const double cos_incidence = receiver.normal.dot(d);
        if (cos_incidence <= 1e-6) continue;
        const auto project = [&](const Vec3& x) {
          return Vec3(x - d * plane.height(x) / cos_incidence);
        };
        add_line(plane, project(a), project(b), false, out);
      }
    }
  }
  return out;
}

}  // namespace imrad
