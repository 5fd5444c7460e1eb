#pragma once
// Sampling primitives of the path-traced reference: directions (cosine-weighted hemisphere,
// uniform cone), uniform points on convex polygons, and rays against convex polygons.
#include <vector>

#include "solver/geometry/polygon.hpp"

namespace imrad {

// An orthonormal frame (t, b, n) around a unit vector n.
struct DirectionFrame {
  Vec3 t, b, n;
  explicit DirectionFrame(const Vec3& unit_n);
  Vec3 to_world(double x, double y, double z) const { return x * t + y * b + z * n; }
};

// Cosine-weighted direction about the frame's n (Malley's method: a uniform disc point lifted
// onto the hemisphere); its density is cos θ / π per steradian.
Vec3 sample_cosine_hemisphere(const DirectionFrame& frame, double u1, double u2);

// Uniform direction inside the cone of half-angle acos(cos_max) about the frame's n; density
// 1 / (2π (1 − cos_max)).
Vec3 sample_uniform_cone(const DirectionFrame& frame, double cos_max, double u1, double u2);

// A convex polygon prepared for uniform sampling: the cumulative areas of its fan triangles.
struct SampledPolygon {
  Polygon polygon;
  Vec3 normal = Vec3::UnitZ();  // unit, of the vertex order (polygon_normal)
  double area_m2 = 0.0;
  std::vector<double> fan_cdf;    // fan_cdf[i] = area of triangles 0..i, the last = area_m2
  double edge_tolerance_m = 0.0;  // for ray tests on the outline, as cross_portals uses
};
SampledPolygon prepare_polygon(Polygon polygon);
// Uniform point on the polygon (density 1 / area_m2).
Vec3 sample_polygon_point(const SampledPolygon& p, double u1, double u2);

// Distance t > 0 along the unit direction where the ray from `origin` meets the convex
// polygon, or a negative value when it misses (parallel, behind, or outside the outline).
double ray_polygon_distance(const SampledPolygon& p, const Vec3& origin,
                            const Vec3& unit_direction);

}  // namespace imrad
