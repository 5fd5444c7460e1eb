#include "viz/render/luminance_image.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "solver/geometry/polygon_split.hpp"
#include "solver/raycast/ray_caster.hpp"
#include "viz/render/polygon_interpolation.hpp"

namespace imrad {
namespace {

// Rays that pass through back faces stop after this many (a pixel deep in a maze of walls).
constexpr int kMaxPassThroughs = 64;

// The cell of polygon p's surface that holds `point` (on p's plane): p itself unless the point
// lies outside it by more than `tolerance_m`. Embree sees every polygon lifted towards its
// front, so a grazing ray can meet the lifted neighbour of the cell its true hit point is in
// (by lift / tan(grazing angle)); interpolating there would extrapolate across a leaf edge,
// where the solution may jump (a hanging vertex). Falls back to p (extrapolating) when no
// cell of the surface holds the point.
std::size_t containing_cell(const RenderSurfaces& surfaces, std::size_t p, const Vec3& point,
                            double tolerance_m) {
  const auto holds = [&](std::size_t q) {
    const Polygon& polygon = surfaces.polygons[q];
    // Coplanar within float coordinates (a block without surface_id holds many planes).
    return std::abs(surfaces.normals[q].dot(point - polygon[0])) <= 1e3 * tolerance_m &&
           contains_point(polygon, surfaces.normals[q], point, tolerance_m) &&
           surfaces.has_values(q);
  };
  if (holds(p) || surfaces.surface_of.size() != surfaces.size()) return p;
  for (const std::size_t q : surfaces.surface_polygons[surfaces.surface_of[p]]) {
    if (q != p && holds(q)) return q;
  }
  return p;
}

}  // namespace

std::size_t LuminanceImage::count(PixelKind kind) const {
  return static_cast<std::size_t>(std::count(kinds.begin(), kinds.end(), kind));
}

LuminanceImage render_luminance(const RenderSurfaces& surfaces, const PinholeCamera& camera,
                                const RenderSettings& settings) {
  const double diameter =
      surfaces.bounds.valid() ? (surfaces.bounds.max - surfaces.bounds.min).norm() : 1.0;
  // Each polygon goes to the caster moved this far along its front normal, so that of two
  // coincident faces back to back (a two_sided surface and its twin) the one facing the ray
  // is hit first; Embree's float vertices are good to ~1e-7 of the scene's size. Hit points
  // are then put back on the true plane, so values are not shifted.
  const double lift_m = 1e-5 * std::max(diameter, 1e-3);
  const double inside_m = 1e-9 * std::max(diameter, 1e-3);  // "in a cell", for hit points
  std::vector<Polygon> lifted(surfaces.polygons);
  for (std::size_t p = 0; p < lifted.size(); ++p) {
    for (Vec3& v : lifted[p]) v += lift_m * surfaces.normals[p];
  }
  const std::unique_ptr<RayCaster> caster = make_embree_ray_caster(lifted);

  LuminanceImage image;
  image.width = camera.width();
  image.height = camera.height();
  const std::size_t w = static_cast<std::size_t>(image.width);
  image.values.assign(w * static_cast<std::size_t>(image.height), 0.0f);
  image.kinds.assign(image.values.size(), PixelKind::miss);
  const Vec3& eye = camera.eye();

  tbb::parallel_for(tbb::blocked_range<int>(0, image.height), [&](const auto& rows) {
    std::vector<ShadowRay> rays(w);
    std::vector<RayHit> hits(w);
    for (int y = rows.begin(); y != rows.end(); ++y) {
      for (std::size_t x = 0; x < w; ++x) {
        rays[x] = {eye, camera.pixel_centre_direction(static_cast<int>(x), y), 0.0,
                   std::numeric_limits<double>::infinity()};
      }
      caster->intersect(rays, hits);
      for (std::size_t x = 0; x < w; ++x) {
        const std::size_t pixel = static_cast<std::size_t>(y) * w + x;
        RayHit hit = hits[x];
        const Vec3& direction = rays[x].direction;
        for (int pass = 0;
             settings.cull_back_faces && hit.hit() && pass < kMaxPassThroughs &&
             surfaces.normals[static_cast<std::size_t>(hit.polygon)].dot(direction) >= 0.0;
             ++pass) {
          hit = caster->intersect(ShadowRay{eye, direction, hit.t + 2.0 * lift_m,
                                            std::numeric_limits<double>::infinity()});
        }
        if (!hit.hit()) continue;  // a miss: the sky is not in result.vtm
        const auto p = static_cast<std::size_t>(hit.polygon);
        const Vec3& normal = surfaces.normals[p];
        const double facing = normal.dot(direction);
        if (facing >= 0.0) {  // the ray meets the back (edge-on counts as back)
          image.kinds[pixel] = PixelKind::back_face;
          continue;
        }
        if (!surfaces.has_values(p)) {
          image.kinds[pixel] = PixelKind::no_array;
          continue;
        }
        // The hit on the polygon's own plane, in double (Embree's t is float, and lifted).
        const Polygon& polygon = surfaces.polygons[p];
        double t = normal.dot(polygon[0] - eye) / facing;
        if (!std::isfinite(t) || t <= 0.0) t = hit.t;
        const Vec3 point = eye + t * direction;
        const std::size_t cell = containing_cell(surfaces, p, point, inside_m);
        image.values[pixel] = static_cast<float>(interpolate_on_polygon(
            surfaces.polygons[cell], surfaces.normals[cell], surfaces.values_of(cell), point));
        image.kinds[pixel] = PixelKind::surface;
      }
    }
  });
  return image;
}

}  // namespace imrad
