#include "solver/analysis/surface_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "solver/geometry/polygon.hpp"

namespace imrad {
namespace {

// Signed distance of `p` inside convex polygon `poly` (normal `n`): min over edges.
double inside_margin(const Polygon& poly, const Vec3& n, const Vec3& p) {
  double worst = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec3 edge = poly[(i + 1) % poly.size()] - poly[i];
    const double length = edge.norm();
    if (length == 0.0) continue;
    worst = std::min(worst, n.cross(edge).dot(p - poly[i]) / length);
  }
  return worst;
}

}  // namespace

namespace {

// A point of a face pressed against another (a table leg's foot on the floor): some other
// active piece lies in the same plane, faces the other way and contains it. No light reaches
// such a face; the solver knows, a path from it escapes below the floor.
bool on_contact_face(const PreparedScene& prepared, const ReceiverSurface& self, const Vec3& p) {
  for (const ReceiverSurface& r : prepared.receivers()) {
    if (&r == &self || !r.active() || r.normal.dot(self.normal) > -0.999999) continue;
    for (const Polygon& piece : r.pieces)
      if (std::abs((p - piece[0]).dot(r.normal)) < 1e-6 && inside_margin(piece, r.normal, p) > 0.0)
        return true;
  }
  return false;
}

}  // namespace

std::vector<SurfacePoint> surface_points(const PreparedScene& prepared, int target_count) {
  double area_m2 = 0.0;
  for (const ReceiverSurface& r : prepared.receivers())
    if (r.active()) area_m2 += r.area_m2;
  std::vector<SurfacePoint> out;
  if (area_m2 <= 0.0 || target_count <= 0) return out;
  const double spacing_m = std::sqrt(area_m2 / target_count);
  for (const ReceiverSurface& r : prepared.receivers()) {
    if (!r.active()) continue;
    for (const Polygon& piece : r.pieces) {
      // A lattice in the piece's plane along its longest edge, offset by half a spacing.
      std::size_t longest = 0;
      for (std::size_t i = 1; i < piece.size(); ++i)
        if ((piece[(i + 1) % piece.size()] - piece[i]).norm() >
            (piece[(longest + 1) % piece.size()] - piece[longest]).norm())
          longest = i;
      const Vec3 u = (piece[(longest + 1) % piece.size()] - piece[longest]).normalized();
      const Vec3 v = r.normal.cross(u);
      double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
      for (const Vec3& p : piece) {
        u0 = std::min(u0, p.dot(u)), u1 = std::max(u1, p.dot(u));
        v0 = std::min(v0, p.dot(v)), v1 = std::max(v1, p.dot(v));
      }
      const double plane = piece[0].dot(r.normal);
      const std::size_t before = out.size();
      for (double a = u0 + 0.5 * spacing_m; a < u1; a += spacing_m)
        for (double b = v0 + 0.5 * spacing_m; b < v1; b += spacing_m) {
          const Vec3 p = a * u + b * v + plane * r.normal;
          if (inside_margin(piece, r.normal, p) < 0.05 * spacing_m ||
              on_contact_face(prepared, r, p))
            continue;
          out.push_back(SurfacePoint{ProbePoint{p, r.normal}, r.surface_id});
        }
      const Vec3 centroid = polygon_centroid(piece);
      if (out.size() == before && polygon_area(piece) > 0.0 &&
          !on_contact_face(prepared, r, centroid))
        out.push_back(SurfacePoint{ProbePoint{centroid, r.normal}, r.surface_id});  // small piece
    }
  }
  return out;
}

std::vector<double> result_values_at(const MultiBlockResult& result,
                                     const std::vector<SurfacePoint>& points,
                                     const std::string& array) {
  // Cells by surface id, across blocks.
  struct CellRef {
    const PolygonMeshBlock* block;
    std::size_t cell;
    const NamedArray* values;
    bool per_point;
  };
  std::unordered_map<int, std::vector<CellRef>> cells;
  for (const PolygonMeshBlock& block : result.blocks) {
    const NamedArray* ids = nullptr;
    const NamedArray* values = nullptr;
    bool per_point = true;
    for (const NamedArray& a : block.cell_arrays)
      if (a.name == "surface_id") ids = &a;
    for (const NamedArray& a : block.point_arrays)
      if (a.name == array) values = &a;
    if (values == nullptr) {
      per_point = false;
      for (const NamedArray& a : block.cell_arrays)
        if (a.name == array) values = &a;
    }
    if (ids == nullptr || values == nullptr) continue;
    for (std::size_t c = 0; c < block.cell_count(); ++c)
      cells[static_cast<int>(ids->values[c])].push_back(CellRef{&block, c, values, per_point});
  }
  std::vector<double> out(points.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto found = cells.find(points[i].surface_id);
    if (found == cells.end()) continue;
    const Vec3& p = points[i].probe.position;
    const Vec3& n = points[i].probe.normal;
    double best_margin = -std::numeric_limits<double>::infinity();
    for (const CellRef& ref : found->second) {
      const PolygonMeshBlock& b = *ref.block;
      const auto first = static_cast<std::size_t>(b.cell_offsets[ref.cell]);
      const auto last = static_cast<std::size_t>(b.cell_offsets[ref.cell + 1]);
      Polygon poly;
      for (std::size_t k = first; k < last; ++k)
        poly.push_back(b.points[static_cast<std::size_t>(b.connectivity[k])]);
      const double margin = inside_margin(poly, n, p);
      if (margin < -1e-9 || margin <= best_margin) continue;
      best_margin = margin;
      if (!ref.per_point) {
        out[i] = ref.values->values[ref.cell];
        continue;
      }
      // Fan triangle (0, k, k+1) containing p, barycentric weights.
      const auto value = [&](std::size_t k) {
        return ref.values->values[static_cast<std::size_t>(b.connectivity[first + k])];
      };
      for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
        const Vec3 e1 = poly[k] - poly[0], e2 = poly[k + 1] - poly[0], d = p - poly[0];
        const double area2 = e1.cross(e2).dot(n);
        if (area2 == 0.0) continue;
        const double wb = d.cross(e2).dot(n) / area2;
        const double wc = e1.cross(d).dot(n) / area2;
        if (wb < -1e-9 || wc < -1e-9 || wb + wc > 1.0 + 1e-9) continue;
        out[i] = (1.0 - wb - wc) * value(0) + wb * value(k) + wc * value(k + 1);
        break;
      }
    }
  }
  return out;
}

}  // namespace imrad
