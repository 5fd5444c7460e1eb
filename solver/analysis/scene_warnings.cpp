#include "solver/analysis/scene_warnings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <sstream>

#include "solver/photometry/intensity_distribution.hpp"
#include "solver/prepared/portal_orientation.hpp"

namespace imrad {
namespace {

// A scene larger than this across is in millimetres or centimetres, not a building in metres.
constexpr double kLargestPlausibleSceneM = 1000.0;
// `lumens` more than this factor from the file's own flux is likely a typing or unit slip.
constexpr double kLumensFactor = 2.0;
// A luminaire that sees the backs of more than this share of the surfaces around it is outside
// its room or inside an object.
constexpr double kBackFacingShare = 0.5;

std::string format_number(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

std::string point_text(const Vec3& p) {
  std::ostringstream s;
  s.precision(4);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

bool any_light(const PreparedScene& scene) {
  if (!scene.scene().luminaires.empty()) return true;
  for (const ReceiverSurface& r : scene.receivers())
    if (r.active() && r.emits()) return true;
  const SkyModel* sky = scene.sky();
  return sky != nullptr && (sky->diffuse_horizontal_lux() > 0.0 || sky->has_sun());
}

// Directions spread over the sphere (a Fibonacci lattice).
std::vector<Vec3> sphere_directions(int n) {
  std::vector<Vec3> out;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z);
    out.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return out;
}

// Of the rays from `p` that meet a surface, the share that meets its back.
double back_facing_share(const PreparedScene& scene, const Vec3& p) {
  std::vector<ShadowRay> rays;
  for (const Vec3& d : sphere_directions(256))
    rays.push_back(
        ShadowRay{p, d, scene.visibility().ray_epsilon_m, 100.0 * scene.scene_diameter_m()});
  std::vector<RayHit> hits(rays.size());
  scene.rays().intersect(rays, hits);
  int met = 0, backs = 0;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (!hits[i].hit()) continue;
    ++met;
    if (hits[i].geometric_normal.dot(rays[i].direction) > 0.0) ++backs;
  }
  return met > 0 ? static_cast<double>(backs) / met : 0.0;
}

}  // namespace

namespace {

// A face drawn over another in one plane, each pair once; a CAD export that doubles every
// face gets the first few and a count.
void add_covered_face_warnings(const PreparedScene& scene, std::vector<std::string>& out) {
  constexpr std::size_t kListed = 10;
  const Scene& s = scene.scene();
  const auto name = [&](int id) {
    const InputSurface& f = s.surfaces.at(static_cast<std::size_t>(id));
    return f.origin + " (layer " + s.layers.at(static_cast<std::size_t>(f.layer)).name + ")";
  };
  const std::vector<CoveredFace>& pairs = scene.covered_faces();
  for (std::size_t i = 0; i < std::min(pairs.size(), kListed); ++i) {
    std::ostringstream w;
    w.precision(3);
    w << "faces " << name(pairs[i].covering) << " and " << name(pairs[i].covered)
      << " overlap in one plane over " << pairs[i].overlap_m2
      << " m²: the first covers the second there, which neither receives nor reflects light";
    out.push_back(w.str());
  }
  if (pairs.size() > kListed)
    out.push_back("and " + std::to_string(pairs.size() - kListed) +
                  " more pairs of faces overlapping in one plane (doubled faces?)");
}

}  // namespace

std::vector<std::string> scene_warnings(const PreparedScene& scene) {
  std::vector<std::string> out;
  const Scene& s = scene.scene();
  if (!any_light(scene))
    out.push_back(
        "no light source: the scene has no luminaire, no luminous surface and no sky or sun "
        "with light, so every result is 0 lux");
  if (scene.scene_diameter_m() > kLargestPlausibleSceneM)
    out.push_back("the scene is " + format_number(scene.scene_diameter_m()) +
                  " m across: if its coordinates are millimetres or centimetres, scale the "
                  "geometry (\"transform\": {\"scale\": 0.001}); imrad reads metres");
  for (const Luminaire& l : s.luminaires) {
    const double share = back_facing_share(scene, l.position);
    std::ostringstream w;
    w.precision(4);
    if (share > kBackFacingShare) {
      w << "luminaire '" << l.name << "' at " << point_text(l.position)
        << " sees the back of the surfaces around it (" << 100.0 * share
        << "% of its rays): it is outside its room or inside an object";
      out.push_back(w.str());
      w.str("");
    }
    if (l.lumens) {
      const double own_lm = IntensityDistribution(l.photometry).total_flux_lm();
      if (own_lm > 0.0 &&
          (*l.lumens > kLumensFactor * own_lm || *l.lumens * kLumensFactor < own_lm)) {
        w << "luminaire '" << l.name << "': lumens " << *l.lumens << " is " << *l.lumens / own_lm
          << " times the flux of " << l.photometry_source << " (" << own_lm
          << " lm): is that intended?";
        out.push_back(w.str());
      }
    }
  }
  std::vector<PortalOpening> portals = scene.portals();
  std::map<int, int> room_hits;
  face_portals_into_rooms(portals, scene.rays(), scene.visibility().ray_epsilon_m,
                          100.0 * scene.scene_diameter_m(), &room_hits);
  for (const auto& [surface, hits] : room_hits)
    if (hits == 0)
      out.push_back("portal " + s.surfaces.at(static_cast<std::size_t>(surface)).origin +
                    ": no ray from it meets a surface on either side, so the light it lets in "
                    "reaches nothing");
  add_covered_face_warnings(scene, out);
  return out;
}

std::vector<std::string> luminaire_lines(const PreparedScene& scene) {
  std::vector<std::string> out;
  for (const Luminaire& l : scene.scene().luminaires) {
    IntensityDistribution d(l.photometry);
    if (l.lumens && d.total_flux_lm() > 0.0) d = d.scaled(*l.lumens / d.total_flux_lm());
    const PhotometricData& table = d.data();
    double peak_c = 0.0, peak_gamma = 0.0, peak = -1.0;
    for (std::size_t ic = 0; ic < table.c_deg.size(); ++ic)
      for (std::size_t ig = 0; ig < table.gamma_deg.size(); ++ig)
        if (table.at(ic, ig) > peak) {
          peak = table.at(ic, ig);
          peak_c = table.c_deg[ic];
          peak_gamma = table.gamma_deg[ig];
        }
    std::ostringstream line;
    line.precision(4);
    line << "luminaire '" << l.name << "' (layer "
         << scene.scene().layers.at(static_cast<std::size_t>(l.layer)).name
         << "): " << d.total_flux_lm() << " lm, peak " << d.max_candela() << " cd at C " << peak_c
         << ", gamma " << peak_gamma << " (" << l.photometry_source << ")";
    out.push_back(line.str());
  }
  return out;
}

}  // namespace imrad
