#include "solver/kernels/sky_kernel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>

#include "solver/photometry/sky_patch_grid.hpp"
#include "tests/solver/photometry/reference_sky.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

using testing::EmptyRayCaster;
using testing::kPi;
using testing::rect_z;
using testing::ReferenceSky;

constexpr double kDiffuseLux = 10000.0;

SkySpec sky_spec(int type, double ground_reflectance = 0.2) {
  SkySpec spec;
  spec.type = type;
  spec.diffuse_horizontal_lux = kDiffuseLux;
  spec.ground_reflectance = ground_reflectance;
  return spec;
}

SkySpec sunny_spec(int type, double altitude_deg, double azimuth_deg, double direct_lux) {
  SkySpec spec = sky_spec(type);
  SunSpec sun;
  sun.altitude_deg = altitude_deg;
  sun.azimuth_deg = azimuth_deg;
  sun.direct_normal_lux = direct_lux;
  spec.sun = sun;
  return spec;
}

double sky_lux(const Vec3& point, const Vec3& normal, const SkyModel& sky, const RayCaster& rays,
               const SkySampling& settings = {}, const std::vector<PortalOpening>& portals = {}) {
  SkyCounters counters;
  return sky_illuminance_lux(point, normal, sky, rays, settings, portals, counters);
}

TEST(SkyKernel, UnobstructedHorizontalEqualsDiffuseForEveryType) {
  // The brief asks 0.5%. Every sky patch lies wholly above a horizontal plane, so the sum is
  // the normalising integral itself: measured within 1e-12, asserted within 1e-9.
  EmptyRayCaster rays;
  for (int type = -1; type <= 15; ++type) {
    for (const auto& [altitude, azimuth] :
         {std::pair{30.0, 180.0}, std::pair{8.0, 75.0}, std::pair{65.0, 300.0}}) {
      const SkyModel sky(sky_spec(type), altitude, azimuth);
      const double e = sky_lux(Vec3::Zero(), Vec3::UnitZ(), sky, rays);
      EXPECT_NEAR(e, kDiffuseLux, 0.005 * kDiffuseLux)
          << "type " << type << " sun " << altitude << "/" << azimuth;
      EXPECT_NEAR(e, kDiffuseLux, 1e-9 * kDiffuseLux);
    }
  }
}

// E on a vertical plane facing `facade_azimuth_deg`, by brute force from the test's own sky:
// the sky half by a 400 × 1600 midpoint sum (error ~1e-5), the ground half exactly (L_g π/2).
double reference_vertical_lux(const ReferenceSky& reference, double zenith_cd_m2,
                              double facade_azimuth_deg, double ground_reflectance) {
  const Vec3 n = ReferenceSky::direction(0.0, facade_azimuth_deg * kPi / 180.0);
  const double sky_part =
      zenith_cd_m2 *
      ReferenceSky::integrate_sky(
          [&](const Vec3& d) { return reference.relative(d) * std::max(0.0, n.dot(d)); }, 400,
          1600);
  return sky_part + ground_reflectance * kDiffuseLux / kPi * (kPi / 2);
}

TEST(SkyKernel, VerticalFacadesMatchBruteForce) {
  // Facades towards the four cardinal points and two oblique ones, against the test's own
  // brute-force sum. Measured worst 6e-5; tolerance 0.05%: the brute force's own error is
  // ~1e-5, and the kernel's only approximation is the Gauss rule on patches an oblique
  // facade's plane cuts.
  EmptyRayCaster rays;
  double worst = 0.0;
  for (const int type : {1, 5, 8, 12, 15}) {
    const double sun_alt = 30.0, sun_az = 160.0;
    const ReferenceSky reference{type, sun_alt, sun_az};
    const double zenith = kDiffuseLux / reference.horizontal_integral(400, 1600);
    const SkyModel sky(sky_spec(type, 0.2), sun_alt, sun_az);
    for (const double facade : {0.0, 90.0, 180.0, 270.0, 33.0, 145.0}) {
      const Vec3 n = direction_from_altitude_azimuth(0.0, facade);
      const double expected = reference_vertical_lux(reference, zenith, facade, 0.2);
      const double e = sky_lux(Vec3::Zero(), n, sky, rays);
      worst = std::max(worst, std::abs(e / expected - 1));
      EXPECT_NEAR(e, expected, 0.0005 * expected) << "type " << type << " facade " << facade;
    }
  }
  std::cout << "[ measured ] vertical facades: worst relative error " << worst << "\n";
}

TEST(SkyKernel, TiltedPlanesMatchBruteForce) {
  // A 40° roof facing south-west and a plane facing down at 60°, clear sky; the ground half
  // by brute force too. Tolerance 0.2% (cut patches, as above).
  EmptyRayCaster rays;
  const double sun_alt = 25.0, sun_az = 230.0;
  ReferenceSky reference{12, sun_alt, sun_az};
  const double zenith = kDiffuseLux / reference.horizontal_integral(400, 1600);
  const SkyModel sky(sky_spec(12, 0.3), sun_alt, sun_az);
  for (const Vec3& n : {direction_from_altitude_azimuth(50.0, 225.0),
                        direction_from_altitude_azimuth(-60.0, 10.0)}) {
    const double sky_part =
        zenith * ReferenceSky::integrate_sky(
                     [&](const Vec3& d) { return reference.relative(d) * std::max(0.0, n.dot(d)); },
                     400, 1600);
    const double ground_part =
        0.3 * kDiffuseLux / kPi *
        ReferenceSky::integrate_sky(
            [&](const Vec3& d) { return std::max(0.0, n.dot(Vec3(d.x(), d.y(), -d.z()))); }, 400,
            1600);
    const double expected = sky_part + ground_part;
    const double e = sky_lux(Vec3::Zero(), n, sky, rays);
    std::cout << "[ measured ] tilted " << n.transpose() << ": " << e << " vs " << expected << "\n";
    EXPECT_NEAR(e, expected, 0.002 * expected);
  }
}

TEST(SkyKernel, UniformSkyVerticalIsHalfPlusGround) {
  // E_v = E_h/2 from the sky + ρ_g E_h/2 from the ground. Facing a cardinal point the plane
  // runs along patch edges (exact up to rounding); at 33° the cut patches' Gauss rule remains
  // (measured 1e-5): tolerance 1e-4.
  EmptyRayCaster rays;
  for (const double rho : {0.0, 0.2, 0.5}) {
    const SkyModel sky(sky_spec(0, rho), 30, 180);
    for (const double facade : {0.0, 33.0, 90.0}) {
      const Vec3 n = direction_from_altitude_azimuth(0.0, facade);
      const double tolerance = facade == 33.0 ? 1e-4 : 1e-9;
      EXPECT_NEAR(sky_lux(Vec3::Zero(), n, sky, rays), kDiffuseLux / 2 * (1 + rho),
                  tolerance * kDiffuseLux)
          << "facade " << facade << " rho " << rho;
    }
    // Facing down: the ground alone, ρ_g E_h.
    EXPECT_NEAR(sky_lux(Vec3::Zero(), -Vec3::UnitZ(), sky, rays), rho * kDiffuseLux,
                1e-9 * kDiffuseLux);
  }
  // With a sun the ground takes the direct part too: ρ_g (E_dh + E_dn sin a) / 2.
  SkySpec spec = sunny_spec(0, 30, 180, 60000);
  const SkyModel sunny(spec, 30, 180);
  EXPECT_NEAR(sky_lux(Vec3::Zero(), Vec3::UnitX(), sunny, rays),
              kDiffuseLux / 2 + 0.2 * (kDiffuseLux + 30000) / 2, 1e-9 * kDiffuseLux);
}

TEST(SkyKernel, Overcast1955VerticalRatio) {
  // E_h = 7π Lz/9; E_v = 2 Lz ∫ (1 + 2 sin a)/3 cos² a da = Lz (3π + 8)/18; ratio
  // (3π + 8)/(14π) = 0.3962. The patches integrate the altitude profile exactly enough
  // (measured 1e-9); tolerance 1e-6.
  EmptyRayCaster rays;
  const SkyModel sky(sky_spec(-1, 0.0), 30, 180);
  const double ratio = sky_lux(Vec3::Zero(), Vec3::UnitY(), sky, rays) / kDiffuseLux;
  const double expected = (3 * kPi + 8) / (14 * kPi);
  EXPECT_NEAR(expected, 0.3962, 1e-4);
  EXPECT_NEAR(ratio, expected, 1e-6 * expected);
  std::cout << "[ measured ] 1955 overcast E_v/E_h = " << ratio << " (exact " << expected << ")\n";
}

// A closed room 4 m wide (x), `depth` deep (y) and 3 m high with a rectangular hole in the south
// wall (y = 0), by default 1 × 1 m at x 1.5..2.5, z 1..2; the wall around the hole is four
// rectangles.
struct Hole {
  double x0 = 1.5, x1 = 2.5, z0 = 1.0, z1 = 2.0;
};
Polygon quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return {a, b, c, d};
}
Polygon wall_y0(double x0, double z0, double x1, double z1) {
  return quad(Vec3(x0, 0, z0), Vec3(x1, 0, z0), Vec3(x1, 0, z1), Vec3(x0, 0, z1));
}
std::vector<Polygon> room_with_hole(const Hole& h = {}, double depth = 3.0) {
  const double d = depth;
  return {rect_z(0, 0, 4, d, 0, true),
          rect_z(0, 0, 4, d, 3, false),
          quad(Vec3(0, d, 0), Vec3(0, d, 3), Vec3(4, d, 3), Vec3(4, d, 0)),
          quad(Vec3(0, 0, 0), Vec3(0, 0, 3), Vec3(0, d, 3), Vec3(0, d, 0)),
          quad(Vec3(4, 0, 0), Vec3(4, d, 0), Vec3(4, d, 3), Vec3(4, 0, 3)),
          wall_y0(0, 0, h.x0, 3),
          wall_y0(h.x1, 0, 4, 3),
          wall_y0(h.x0, 0, h.x1, h.z0),
          wall_y0(h.x0, h.z1, h.x1, 3)};
}
PortalOpening hole_portal(double transmittance, const Hole& h = {}) {
  return PortalOpening{wall_y0(h.x0, h.z0, h.x1, h.z1), Vec3::UnitY(), transmittance};
}

// ∫ over the rectangle corner + s u + t v (s, t in 0..1) of L(ω) cos θ_p cos θ_q / r² dA, a
// cells × cells midpoint sum (error < 1e-5 at 500, < 1e-4 at 200).
double reference_through_rectangle(const Vec3& p, const Vec3& n, const SkyModel& sky,
                                   const Vec3& corner, const Vec3& u, const Vec3& v, int cells) {
  const Vec3 plane_normal = u.cross(v).normalized();
  const double cell_area = u.cross(v).norm() / (cells * cells);
  double sum = 0.0;
  for (int i = 0; i < cells; ++i) {
    for (int j = 0; j < cells; ++j) {
      const Vec3 q = corner + (i + 0.5) / cells * u + (j + 0.5) / cells * v;
      const Vec3 d = q - p;
      const double r2 = d.squaredNorm();
      const Vec3 w = d / std::sqrt(r2);
      const double cos_p = n.dot(w);
      if (cos_p <= 0) continue;
      sum += sky.luminance_cd_m2(w) * cos_p * std::abs(w.dot(plane_normal)) / r2 * cell_area;
    }
  }
  return sum;
}

double reference_through_hole(const Vec3& p, const Vec3& n, const SkyModel& sky, const Hole& h = {},
                              int cells = 500) {
  return reference_through_rectangle(p, n, sky, Vec3(h.x0, 0, h.z0), Vec3(h.x1 - h.x0, 0, 0),
                                     Vec3(0, 0, h.z1 - h.z0), cells);
}

struct OpeningCase {
  Vec3 point, normal;
  Hole hole;
};

// The box-room cases: the 1 × 1 m hole seen from desk height facing up, from eye height facing
// it, from high up looking down through it at the ground, off to the side facing south-east,
// from 0.3 m in front of it (facing it, and facing up below its sill), from deep in the room
// (on the floor at the back, high in a back corner facing it, low in a back corner facing up),
// and a 0.5 × 0.5 m hole from close, mid-room, the back and the side.
std::vector<OpeningCase> opening_cases() {
  const Hole big;
  const Hole small{1.75, 2.25, 1.25, 1.75};
  const Vec3 up = Vec3::UnitZ(), to_window = -Vec3::UnitY();
  const Vec3 south_east = Vec3(1, -1, 0).normalized();
  return {{Vec3(2.0, 1.5, 0.8), up, big},          {Vec3(2.0, 1.0, 1.5), to_window, big},
          {Vec3(2.0, 0.8, 2.7), to_window, big},   {Vec3(0.7, 1.2, 1.2), south_east, big},
          {Vec3(2.0, 0.3, 1.5), to_window, big},   {Vec3(2.2, 0.3, 0.9), up, big},
          {Vec3(2.0, 2.8, 0.3), up, big},          {Vec3(3.7, 2.8, 2.6), to_window, big},
          {Vec3(0.3, 2.7, 0.2), up, big},          {Vec3(1.0, 2.0, 1.2), to_window, big},
          {Vec3(2.0, 0.3, 1.5), to_window, small}, {Vec3(2.0, 1.5, 0.8), up, small},
          {Vec3(2.0, 2.8, 1.5), to_window, small}, {Vec3(0.7, 1.2, 1.2), south_east, small},
          {Vec3(3.5, 2.5, 0.5), up, small}};
}

SkySampling without_refinement() {
  SkySampling s;
  s.boundary_split_per_side = 1;  // one ray per patch, as before refinement existed
  return s;
}

TEST(SkyKernel, OpeningWithAndWithoutPortalMatchesIntegral) {
  const SkyModel sky(sunny_spec(12, 30, 190, 60000), 30, 190);
  // The same sky in 16384 patches: fine enough without refinement.
  const SkyModel fine_sky(sunny_spec(12, 30, 190, 60000), 30, 190, 16384);
  const SkySampling defaults;  // portal pieces of form factor <= 1/1024; refinement on
  const std::vector<OpeningCase> cases = opening_cases();
  double worst_portal = 0.0, worst_default = 0.0, worst_apart = 0.0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const OpeningCase& c = cases[k];
    const auto caster = make_embree_ray_caster(room_with_hole(c.hole));
    const double expected = reference_through_hole(c.point, c.normal, sky, c.hole);
    SkyCounters portal_counters, counters, before_counters;
    const double with_portal = sky_illuminance_lux(c.point, c.normal, sky, *caster, defaults,
                                                   {hole_portal(1.0, c.hole)}, portal_counters);
    const double without =
        sky_illuminance_lux(c.point, c.normal, sky, *caster, defaults, {}, counters);
    const double before = sky_illuminance_lux(c.point, c.normal, sky, *caster, without_refinement(),
                                              {}, before_counters);
    std::cout << "[ measured ] opening " << k << " at (" << c.point.transpose() << "): reference "
              << expected << " lx; portal " << with_portal << " (" << portal_counters.sky_rays
              << " rays); patches " << without << " (" << counters.sky_rays
              << " rays); one ray per patch " << before << " (" << before_counters.sky_rays
              << " rays, " << 100 * (before / expected - 1) << "%)\n";
    worst_portal = std::max(worst_portal, std::abs(with_portal / expected - 1));
    worst_default = std::max(worst_default, std::abs(without / expected - 1));
    worst_apart = std::max(worst_apart, std::abs(without / with_portal - 1));
    // Portal pieces small in form factor and solid angle, split at the horizon: measured
    // <= 0.3%; tolerance 1%.
    EXPECT_NEAR(with_portal, expected, 0.01 * expected) << "case " << k;
    // SPEC.md §2: the same light with and without portals, to the 2% (refined patches,
    // edges located within the sub-cells: measured <= 0.25%).
    EXPECT_NEAR(without, expected, 0.02 * expected) << "case " << k;
    EXPECT_NEAR(without, with_portal, 0.02 * with_portal) << "case " << k;
    // Transmittance scales the portal result exactly, but for the pieces' weights being kept
    // in single precision (sky_view.hpp: 6e-8 relative each).
    EXPECT_NEAR(sky_lux(c.point, c.normal, sky, *caster, defaults, {hole_portal(0.6, c.hole)}),
                0.6 * with_portal, 1e-7 * expected);
    if (k < 4) {
      // The original four cases, where even uniform sampling gets within 2%: 16384 patches
      // refined, and 4 × 4 rays through every one of 1024 patches unrefined (measured 0.75%).
      EXPECT_NEAR(sky_lux(c.point, c.normal, fine_sky, *caster), expected, 0.02 * expected);
      SkySampling four_by_four = without_refinement();
      four_by_four.patch_rays_per_side = 4;
      EXPECT_NEAR(sky_lux(c.point, c.normal, sky, *caster, four_by_four), expected,
                  0.02 * expected);
    }
  }
  std::cout << "[ measured ] openings: worst portal error " << worst_portal
            << ", worst no-portal error " << worst_default << ", worst no-portal vs portal "
            << worst_apart << "\n";
}

TEST(SkyKernel, SkylightWithAndWithoutPortalMatchesIntegral) {
  // A 1 × 1 m hole in the ceiling of the 4 × 3 × 3 m room (x 1.5..2.5, y 1..2): its edges cross
  // the patch grid near the zenith, where the bands are narrow wedges.
  const SkyModel sky(sunny_spec(12, 30, 190, 60000), 30, 190);
  const Vec3 corner(1.5, 1, 3), u(1, 0, 0), v(0, 1, 0);
  const Polygon hole{corner, corner + v, corner + u + v, corner + u};  // facing down, inwards
  const std::vector<Polygon> room = {
      rect_z(0, 0, 4, 3, 0, true),
      rect_z(0, 0, 4, 1, 3, false),
      rect_z(0, 2, 4, 3, 3, false),
      rect_z(0, 1, 1.5, 2, 3, false),
      rect_z(2.5, 1, 4, 2, 3, false),
      wall_y0(0, 0, 4, 3),
      quad(Vec3(0, 3, 0), Vec3(0, 3, 3), Vec3(4, 3, 3), Vec3(4, 3, 0)),
      quad(Vec3(0, 0, 0), Vec3(0, 0, 3), Vec3(0, 3, 3), Vec3(0, 3, 0)),
      quad(Vec3(4, 0, 0), Vec3(4, 3, 0), Vec3(4, 3, 3), Vec3(4, 0, 3))};
  const auto caster = make_embree_ray_caster(room);
  const PortalOpening portal{hole, -Vec3::UnitZ(), 1.0};
  struct Case {
    Vec3 point, normal;
  };
  // Below its middle facing up, high up close under it, off to a corner, a wall facing north.
  for (const Case& c :
       {Case{Vec3(2.0, 1.5, 0.8), Vec3::UnitZ()}, Case{Vec3(2.3, 1.6, 2.6), Vec3::UnitZ()},
        Case{Vec3(0.4, 2.7, 0.2), Vec3::UnitZ()}, Case{Vec3(2.0, 0.2, 1.5), Vec3::UnitY()}}) {
    const double expected = reference_through_rectangle(c.point, c.normal, sky, corner, u, v, 500);
    SkyCounters counters;
    const double without = sky_illuminance_lux(c.point, c.normal, sky, *caster, {}, {}, counters);
    const double with_portal = sky_lux(c.point, c.normal, sky, *caster, {}, {portal});
    const double before = sky_lux(c.point, c.normal, sky, *caster, without_refinement());
    std::cout << "[ measured ] skylight at (" << c.point.transpose() << "): reference " << expected
              << " lx; portal " << with_portal << "; patches " << without << " ("
              << counters.sky_rays << " rays); one ray per patch " << before << "\n";
    EXPECT_NEAR(with_portal, expected, 0.01 * expected);
    EXPECT_NEAR(without, expected, 0.02 * expected);
    EXPECT_NEAR(without, with_portal, 0.02 * with_portal);
  }
}

TEST(SkyKernel, RefinementCostsNoRayWhereAllRaysAgree) {
  // Open sky (nothing or something far away) and a closed room: every patch ray agrees, so
  // refinement adds no ray and changes nothing.
  const SkyModel sky(sunny_spec(12, 30, 190, 60000), 30, 190);
  std::vector<Polygon> walls = room_with_hole();
  walls.push_back(wall_y0(1.5, 1, 2.5, 2));  // close the hole
  const auto closed = make_embree_ray_caster(walls);
  const auto far_away = make_embree_ray_caster({rect_z(100, 100, 101, 101, 0, true)});
  EmptyRayCaster nothing;
  const std::vector<Vec3> normals = {Vec3::UnitZ(), -Vec3::UnitY(), Vec3(1, 1, 1).normalized(),
                                     Vec3(0.3, -0.2, -0.93).normalized()};
  for (const RayCaster* rays :
       {static_cast<const RayCaster*>(&nothing), static_cast<const RayCaster*>(far_away.get()),
        static_cast<const RayCaster*>(closed.get())}) {
    for (const Vec3& n : normals) {
      const Vec3 p(2, 1.5, 0.8);
      SkyCounters now, before;
      const double e = sky_illuminance_lux(p, n, sky, *rays, {}, {}, now);
      const double e_before =
          sky_illuminance_lux(p, n, sky, *rays, without_refinement(), {}, before);
      EXPECT_EQ(now.sky_rays, before.sky_rays) << n.transpose();
      EXPECT_LE(now.sky_rays, sky.patches().size());
      EXPECT_EQ(e, e_before) << n.transpose();
      if (rays == closed.get()) {
        EXPECT_EQ(e, 0.0);
      }
    }
  }
}

TEST(SkyKernel, RefinedRaysStayWithinBudgetNearWindows) {
  // Refinement follows the window's outline only: at the default settings measured at most
  // 7.5 × the one-ray-per-patch count (0.3 m in front of the 1 m window, which fills a third of
  // the view); the budget asserted is 10 ×.
  const SkyModel sky(sunny_spec(12, 30, 190, 60000), 30, 190);
  for (const OpeningCase& c : opening_cases()) {
    const auto caster = make_embree_ray_caster(room_with_hole(c.hole));
    SkyCounters now, before;
    sky_illuminance_lux(c.point, c.normal, sky, *caster, {}, {}, now);
    sky_illuminance_lux(c.point, c.normal, sky, *caster, without_refinement(), {}, before);
    EXPECT_GT(now.sky_rays, before.sky_rays);
    EXPECT_LE(now.sky_rays, 10 * before.sky_rays) << c.point.transpose();
  }
}

TEST(SkyKernel, StraightEdgeAcrossPatchesIsLocated) {
  // A huge tilted plane 0.3 m from the point hides the sky beyond it: the visible sky is the
  // lune {z > 0, ω·m < 0}, bounded by a great circle running obliquely across the patch grid.
  // Uniform sky, point facing up: ∫ ω dω over a lune is (π/2)(u1 + u2), u the inward normals
  // of its two edges (Lambert), so E = L (π/2)(1 − m_z). The plane's finite 200 km size lets
  // through directions within 2e-6 rad of it (negligible).
  const SkyModel sky(sky_spec(0, 0.0), 30, 180);
  const Vec3 m = Vec3(std::cos(0.35), std::sin(0.35), 0.4).normalized();  // towards the plane
  const Vec3 t1 = m.cross(Vec3::UnitZ()).normalized();
  const Vec3 t2 = m.cross(t1);
  const Vec3 c = 0.3 * m;
  const auto caster = make_embree_ray_caster({{c - 1e5 * t1 - 1e5 * t2, c + 1e5 * t1 - 1e5 * t2,
                                               c + 1e5 * t1 + 1e5 * t2, c - 1e5 * t1 + 1e5 * t2}});
  const double expected = sky.zenith_luminance_cd_m2() * kPi / 2 * (1 - m.z());
  SkyCounters counters, before_counters;
  const double e = sky_illuminance_lux(Vec3::Zero(), Vec3::UnitZ(), sky, *caster, {}, {}, counters);
  const double before = sky_illuminance_lux(Vec3::Zero(), Vec3::UnitZ(), sky, *caster,
                                            without_refinement(), {}, before_counters);
  std::cout << "[ measured ] half-space edge: expected " << expected << " lx, refined " << e << " ("
            << counters.sky_rays << " rays), one ray per patch " << before << " ("
            << before_counters.sky_rays << " rays)\n";
  // Edges located to 1/16 of a quarter patch: tolerance 0.2%.
  EXPECT_NEAR(e, expected, 0.002 * expected);
}

// The smallest angle from the direction to the hole's centre to the hole's edges, seen from p:
// the radius of a spherical cap centred there that the opening contains.
double inscribed_cap_rad(const Vec3& p, const Hole& h) {
  const std::array<Vec3, 4> corners = {Vec3(h.x0, 0, h.z0), Vec3(h.x1, 0, h.z0),
                                       Vec3(h.x1, 0, h.z1), Vec3(h.x0, 0, h.z1)};
  const Vec3 centre = (Vec3(0.5 * (h.x0 + h.x1), 0, 0.5 * (h.z0 + h.z1)) - p).normalized();
  double radius = kPi;
  for (std::size_t i = 0; i < 4; ++i) {
    // The angle from the centre to the great circle through an edge (the nearest point of that
    // circle lies on the edge for a rectangle seen from inside the room).
    const Vec3 n = (corners[i] - p).cross(corners[(i + 1) % 4] - p).normalized();
    radius = std::min(radius, std::asin(std::min(1.0, std::abs(n.dot(centre)))));
  }
  return radius;
}

TEST(SkyKernel, OpeningHoldingARayGapCapIsAlwaysFound) {
  // sky_patch_ray_gap_rad: an opening holding a cap of that radius holds some patch's ray. A
  // 0.4 × 0.4 m hole in an 8 m deep room, seen from points on a 7 × 7 × 7 grid facing it: every
  // point whose cap is that large sees the sky, and then within 2% of the portal result
  // (measured 0.6%); smaller openings may be missed (counted, not asserted).
  const SkyModel sky(sunny_spec(12, 30, 190, 60000), 30, 190);
  const double gap = sky_patch_ray_gap_rad(sky.patches());
  EXPECT_NEAR(gap * 180 / kPi, 3.27, 0.05);
  const Hole hole{1.8, 2.2, 1.3, 1.7};
  const auto caster = make_embree_ray_caster(room_with_hole(hole, 8.0));
  int guaranteed = 0, smaller = 0, smaller_missed = 0;
  double worst = 0.0;
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      for (int k = 0; k < 7; ++k) {
        const Vec3 p(0.5 + 0.5 * i, 2.0 + 0.9 * j, 0.3 + 0.4 * k);
        const Vec3 n = -Vec3::UnitY();
        const double cap = inscribed_cap_rad(p, hole);
        const double e = sky_lux(p, n, sky, *caster);
        if (cap < gap) {
          ++smaller;
          if (e == 0.0) ++smaller_missed;
          continue;
        }
        ++guaranteed;
        EXPECT_GT(e, 0.0) << p.transpose() << " cap " << cap;
        const double portal = sky_lux(p, n, sky, *caster, {}, {hole_portal(1.0, hole)});
        worst = std::max(worst, std::abs(e / portal - 1));
        EXPECT_NEAR(e, portal, 0.02 * portal) << p.transpose();
      }
    }
  }
  std::cout << "[ measured ] ray gap " << gap * 180 / kPi << " deg; " << guaranteed
            << " points with a larger cap, all found, worst " << worst << " from the portal; "
            << smaller << " with a smaller cap, " << smaller_missed << " missed\n";
  EXPECT_GT(guaranteed, 50);
  EXPECT_GT(smaller, 50);
}

TEST(SkyKernel, RoomSweepAgreesWithPortal) {
  // Points on a 3 × 3 × 3 grid in the room with either hole, four orientations, wherever the
  // hole gives more than 5 lx. Without portals within 2% of the reference and of the portal
  // (measured 0.55%), except openings narrower than a patch seen edge-on from close by (the
  // small hole from 0.3 m to its side: measured 6 of 162 points missed, all below 25 lx).
  const SkyModel sky(sunny_spec(12, 30, 190, 60000), 30, 190);
  const Hole big;
  const Hole small{1.75, 2.25, 1.25, 1.75};
  int points = 0, missed = 0;
  double worst = 0.0;
  for (const Hole& h : {big, small}) {
    const auto caster = make_embree_ray_caster(room_with_hole(h));
    for (const double x : {0.3, 2.0, 3.7})
      for (const double y : {0.3, 1.0, 2.8})
        for (const double z : {0.2, 1.1, 2.4})
          for (const Vec3& n :
               {Vec3(0, 0, 1), Vec3(0, -1, 0), Vec3(1, 0, 0), Vec3(Vec3(1, -1, 0).normalized())}) {
            const Vec3 p(x, y, z);
            const double expected = reference_through_hole(p, n, sky, h, 200);
            if (expected <= 5.0) continue;
            ++points;
            const double e = sky_lux(p, n, sky, *caster);
            if (e == 0.0 && h.x0 == small.x0 && expected < 25.0) {
              ++missed;
              continue;
            }
            const double portal = sky_lux(p, n, sky, *caster, {}, {hole_portal(1.0, h)});
            worst = std::max(worst, std::abs(e / expected - 1));
            EXPECT_NEAR(e, expected, 0.02 * expected) << p.transpose() << " n " << n.transpose();
            EXPECT_NEAR(e, portal, 0.02 * portal) << p.transpose() << " n " << n.transpose();
          }
  }
  std::cout << "[ measured ] room sweep: " << points << " points, " << missed
            << " missed, worst error of the rest " << worst << "\n";
  EXPECT_LE(missed, 6);
}

TEST(SkyKernel, PortalSeenFromOutsideOrBehindGivesNothing) {
  EmptyRayCaster rays;
  const SkyModel sky(sky_spec(1), 30, 180);
  // Outside the room (y < 0): the portal's inward normal faces away.
  EXPECT_EQ(sky_lux(Vec3(2, -1, 1.5), Vec3::UnitY(), sky, rays, {}, {hole_portal(1.0)}), 0.0);
  // Inside, but the receiver faces away from the portal.
  EXPECT_EQ(sky_lux(Vec3(2, 1, 1.5), Vec3::UnitY(), sky, rays, {}, {hole_portal(1.0)}), 0.0);
}

TEST(SkyKernel, DoubleGlazingMultipliesAndCountsOnce) {
  // A second portal 5 cm outside the hole (the same size): every sky direction through the
  // hole crosses both, so the result is T1 T2 times the single opening, not twice anything.
  const auto caster = make_embree_ray_caster(room_with_hole());
  const SkyModel sky(sky_spec(12), 30, 190);
  const Vec3 p(2.0, 1.5, 0.8);
  const double single = sky_lux(p, Vec3::UnitZ(), sky, *caster, {}, {hole_portal(1.0)});
  PortalOpening outer = hole_portal(0.9);
  for (Vec3& v : outer.polygon) v.y() = -0.05;
  const double doubled = sky_lux(p, Vec3::UnitZ(), sky, *caster, {}, {hole_portal(0.8), outer});
  // Directions through both panes get T1 T2 = 0.72; those through the hole that pass beside
  // the outer pane (5 cm further out, grazing the hole's edges) only T1 = 0.8; those through
  // the outer pane beside the hole meet the wall. So 0.72 × single <= pair <= 0.8 × single,
  // and the pair is within 3% of 0.72 × single (the edge band is thin).
  EXPECT_GE(doubled, 0.72 * single * (1 - 1e-9));
  EXPECT_LE(doubled, 0.8 * single);
  EXPECT_NEAR(doubled, 0.72 * single, 0.03 * 0.72 * single);
}

TEST(SkyKernel, ClosedRoomSeesNoSky) {
  std::vector<Polygon> walls = room_with_hole();
  walls.push_back(wall_y0(1.5, 1, 2.5, 2));  // close the hole
  const auto caster = make_embree_ray_caster(walls);
  const SkyModel sky(sky_spec(12), 30, 190);
  SkyCounters counters;
  EXPECT_EQ(sky_illuminance_lux(Vec3(2, 1.5, 0.8), Vec3::UnitZ(), sky, *caster, {}, {}, counters),
            0.0);
  // One ray per sky patch (all lie above the plane), none for the ground.
  const auto sky_patches = std::count_if(sky.patches().begin(), sky.patches().end(),
                                         [](const SkyPatch& p) { return !p.ground; });
  EXPECT_EQ(counters.sky_rays, static_cast<std::uint64_t>(sky_patches));
  EXPECT_NEAR(static_cast<double>(sky_patches), 1024.0, 100.0);
}

// ---- the sun ----

TEST(SunKernel, CosineLawOnPlanesOfSeveralOrientations) {
  EmptyRayCaster rays;
  const SkyModel sky(sunny_spec(12, 35, 140, 70000), 35, 140);
  const Vec3 sun = direction_from_altitude_azimuth(35, 140);
  const std::vector<Vec3> normals = {Vec3::UnitZ(), -Vec3::UnitY(),
                                     Vec3::UnitX(), Vec3(1, -1, 1).normalized(),
                                     sun,           Vec3(0.2, 0.1, 0.97).normalized()};
  for (const Vec3& n : normals) {
    SkyCounters counters;
    const double e = sun_illuminance_lux(Vec3::Zero(), n, sky, rays, {}, counters);
    EXPECT_NEAR(e, 70000 * std::max(0.0, n.dot(sun)), 1e-9 * 70000) << n.transpose();
    EXPECT_EQ(counters.sun_rays, 5u);  // centre + 4 rim probes, all unblocked
  }
  SkyCounters counters;
  // Facing away, and edge-on: nothing, and no rays spent.
  EXPECT_EQ(sun_illuminance_lux(Vec3::Zero(), -sun, sky, rays, {}, counters), 0.0);
  EXPECT_EQ(sun_illuminance_lux(Vec3::Zero(), Vec3::UnitY(), sky, rays, {}, counters), 0.0);
  EXPECT_EQ(counters.sun_rays, 0u);
}

TEST(SunKernel, NoSunGivesNothing) {
  EmptyRayCaster rays;
  SkyCounters counters;
  const SkyModel below(sunny_spec(12, -2, 140, 70000), -2, 140);
  EXPECT_EQ(sun_illuminance_lux(Vec3::Zero(), Vec3::UnitZ(), below, rays, {}, counters), 0.0);
  const SkyModel sunless(sky_spec(12), 35, 140);
  EXPECT_EQ(sun_illuminance_lux(Vec3::Zero(), Vec3::UnitZ(), sunless, rays, {}, counters), 0.0);
}

TEST(SunKernel, UmbraLitSideAndPenumbra) {
  // Sun due south at 45°; a wall in the plane y = -1 (x −5..5, z 0..2) shades the ground
  // behind it to y = -1 + 2 = +1. The sun's half-width 0.265° spreads the shadow edge by
  // ±2.83 m × tan 0.265° = ±1.3 cm along y.
  const SkyModel sky(sunny_spec(1, 45, 180, 50000), 45, 180);
  const auto caster = make_embree_ray_caster(
      {Polygon{Vec3(-5, -1, 0), Vec3(5, -1, 0), Vec3(5, -1, 2), Vec3(-5, -1, 2)}});
  const double lit = 50000 * std::sin(kPi / 4);
  SkyCounters counters;
  EXPECT_EQ(sun_illuminance_lux(Vec3(0, 0, 0), Vec3::UnitZ(), sky, *caster, {}, counters), 0.0);
  EXPECT_NEAR(sun_illuminance_lux(Vec3(0, 2, 0), Vec3::UnitZ(), sky, *caster, {}, counters), lit,
              1e-9 * lit);
  EXPECT_NEAR(sun_illuminance_lux(Vec3(0, -2, 0), Vec3::UnitZ(), sky, *caster, {}, counters), lit,
              1e-9 * lit);
  EXPECT_EQ(counters.sun_penumbrae, 0u);
  // On the shadow's edge half the disc shows (64 rays over the disc: ±1/8 for the grid).
  const double edge = sun_illuminance_lux(Vec3(0, 1, 0), Vec3::UnitZ(), sky, *caster, {}, counters);
  EXPECT_NEAR(edge, 0.5 * lit, 0.125 * lit);
  EXPECT_EQ(counters.sun_penumbrae, 1u);
  // With rim_probes = 0: hard shadows from the centre ray only.
  SunSampling hard;
  hard.rim_probes = 0;
  SkyCounters hard_counters;
  const double just_lit =
      sun_illuminance_lux(Vec3(0, 1.005, 0), Vec3::UnitZ(), sky, *caster, hard, hard_counters);
  EXPECT_NEAR(just_lit, lit, 1e-9 * lit);
  EXPECT_EQ(hard_counters.sun_rays, 1u);
}

TEST(SunKernel, ThroughAPortalTakesItsTransmittance) {
  // The room's hole faces south; the sun at 30° due south shines in through it.
  const auto caster = make_embree_ray_caster(room_with_hole());
  const SkyModel sky(sunny_spec(12, 30, 180, 60000), 30, 180);
  const Vec3 sun = sky.sun_direction();
  // Floor point whose sun ray passes the middle of the hole (2, 0, 1.5): 1.5 / tan 30° = 2.6.
  const Vec3 p(2.0, 1.5 / std::tan(kPi / 6), 0.0);
  SkyCounters counters;
  const double lit = 60000 * sun.z();
  EXPECT_NEAR(sun_illuminance_lux(p, Vec3::UnitZ(), sky, *caster, {}, counters), lit, 1e-9 * lit);
  EXPECT_NEAR(sun_illuminance_lux(p, Vec3::UnitZ(), sky, *caster, {}, {hole_portal(0.7)}, counters),
              0.7 * lit, 1e-9 * lit);
  // A floor point to the side sees the wall, not the hole (its ray meets y = 0 at x = 3.5).
  EXPECT_EQ(sun_illuminance_lux(Vec3(3.5, 2.6, 0.0), Vec3::UnitZ(), sky, *caster, {},
                                {hole_portal(0.7)}, counters),
            0.0);
}

}  // namespace
}  // namespace imrad
