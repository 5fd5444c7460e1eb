// Sky views (solver/kernels/sky_view.hpp, sky_view_cache.hpp): what a point sees of the sky
// through portals, kept so that a new sky is summed without rays. The view must not depend on
// the sky it was recorded under, and its 8-byte pieces must keep directions and the horizon.
#include "solver/kernels/sky_view.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solver/kernels/sky_kernel.hpp"
#include "solver/kernels/sky_view_cache.hpp"
#include "solver/raycast/ray_caster.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

using testing::rect_z;

SkySpec sunny(double altitude_deg, double azimuth_deg) {
  SkySpec s;
  s.type = 12;
  s.diffuse_horizontal_lux = 10000.0;
  s.sun = SunSpec{};
  s.sun->altitude_deg = altitude_deg;
  s.sun->azimuth_deg = azimuth_deg;
  s.sun->direct_normal_lux = 40000.0;
  return s;
}

Polygon wall_y0(double x0, double z0, double x1, double z1) {
  return {Vec3(x0, 0, z0), Vec3(x1, 0, z0), Vec3(x1, 0, z1), Vec3(x0, 0, z1)};
}

// A 4 × 3 × 3 m room, a 2 × 1.3 m window in its south wall (y = 0), a post outside it.
std::vector<Polygon> room() {
  return {rect_z(0, 0, 4, 3, 0, true),
          rect_z(0, 0, 4, 3, 3, false),
          wall_y0(0, 0, 1, 3),
          wall_y0(3, 0, 4, 3),
          wall_y0(1, 0, 3, 0.9),
          wall_y0(1, 2.2, 3, 3),
          {Vec3(0, 3, 0), Vec3(0, 3, 3), Vec3(4, 3, 3), Vec3(4, 3, 0)},
          {Vec3(0, 0, 0), Vec3(0, 0, 3), Vec3(0, 3, 3), Vec3(0, 3, 0)},
          {Vec3(4, 0, 0), Vec3(4, 3, 0), Vec3(4, 3, 3), Vec3(4, 0, 3)},
          {Vec3(1.8, -1.0, 0), Vec3(2.2, -1.0, 0), Vec3(2.2, -1.0, 2.5), Vec3(1.8, -1.0, 2.5)}};
}

TEST(SkyView, PiecesKeepDirectionsWithinTheirQuantumAndTheHorizon) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  double worst_rad = 0.0;
  for (int i = 0; i < 20000; ++i) {
    Vec3 d(g(rng), g(rng), g(rng));
    if (i < 6) d = Vec3::Zero(), d[i % 3] = i < 3 ? 1.0 : -1.0;  // the octahedron's vertices
    d.normalize();
    const bool ground = d.z() < 0.0;
    const SkyViewPiece p = make_sky_view_piece(d, 0.25, ground);
    worst_rad = std::max(worst_rad, std::acos(std::clamp(sky_view_direction(p).dot(d), -1.0, 1.0)));
    EXPECT_EQ(p.weight_sr < 0.0f, ground);
    EXPECT_FLOAT_EQ(std::abs(p.weight_sr), 0.25f);
  }
  // 2 × 16 bits over the octahedron's [-1, 1]²: half a cell's diagonal is 2.2e-5, up to ~3×
  // that in angle where the map stretches most; measured 6.1e-5 rad (a piece spans ~0.03 rad).
  EXPECT_LT(worst_rad, 8e-5);
}

TEST(SkyView, GroundPiecesTakeTheGroundsLuminanceAtAnyDirection) {
  const SkyModel sky = make_sky_model(sunny(30, 180));
  // A sky piece quantised onto (or just under) the horizon is still sky; a ground piece is
  // ground wherever it points.
  const std::vector<SkyViewPiece> ground{make_sky_view_piece(Vec3(0, -1, 0), 0.5, true)};
  EXPECT_DOUBLE_EQ(sky_view_illuminance_lux(ground, sky), 0.5 * sky.ground_luminance_cd_m2());
  const Vec3 horizon(0, -1, 0);
  const std::vector<SkyViewPiece> low_sky{make_sky_view_piece(horizon, 0.5, false)};
  // Within the direction's quantum (8e-5 rad) times the indicatrix's gradient there (~2/rad).
  EXPECT_NEAR(sky_view_illuminance_lux(low_sky, sky), 0.5 * sky.luminance_cd_m2(horizon),
              2e-4 * 0.5 * sky.luminance_cd_m2(horizon));
}

TEST(SkyView, AViewRecordedUnderOneSkyGivesAnotherSkyExactly) {
  const auto caster = make_embree_ray_caster(room());
  const std::vector<PortalOpening> portals{
      PortalOpening{wall_y0(1, 0.9, 3, 2.2), Vec3::UnitY(), 0.8}};
  const SkyModel before = make_sky_model(sunny(30, 180));
  const SkyModel after = make_sky_model(sunny(5, 120));
  const SkySampling settings;
  const std::vector<std::pair<Vec3, Vec3>> points = {{Vec3(2, 1.5, 0.001), Vec3::UnitZ()},
                                                     {Vec3(0.5, 2.5, 0.8), Vec3::UnitZ()},
                                                     {Vec3(2, 2.999, 1.5), -Vec3::UnitY()},
                                                     {Vec3(3.999, 1.0, 1.2), -Vec3::UnitX()},
                                                     {Vec3(2, 1.0, 2.999), -Vec3::UnitZ()}};
  for (const auto& [p, n] : points) {
    SkyCounters recorded, fresh;
    std::vector<SkyViewPiece> view;
    portal_sky_view(p, n, *caster, settings, portals, recorded, view);
    ASSERT_FALSE(view.empty());
    // The view is geometry only: what a fresh evaluation under the new sky gives, bit for bit.
    EXPECT_EQ(sky_view_illuminance_lux(view, after),
              sky_illuminance_lux(p, n, after, *caster, settings, portals, fresh));
    EXPECT_EQ(sky_view_illuminance_lux(view, before),
              sky_illuminance_lux(p, n, before, *caster, settings, portals, fresh));
    EXPECT_NE(sky_view_illuminance_lux(view, after), sky_view_illuminance_lux(view, before));
    // Blocked pieces (the post) and none of zero weight are kept.
    EXPECT_LE(view.size(), recorded.portal_pieces);
  }
}

TEST(SkyViewCache, KeepsViewsPerSurfaceAndDropsThemOnRequest) {
  SkyViewCache cache;
  const Vec3 n = Vec3::UnitZ();
  const std::vector<SkyViewPiece> two{make_sky_view_piece(Vec3(0, -1, 1).normalized(), 0.1, false),
                                      make_sky_view_piece(Vec3(0, -1, -1).normalized(), 0.2, true)};
  for (int i = 0; i < 10; ++i)
    cache.shard(3).views.emplace(SkyViewCache::Key{Vec3(i, 0, 0), n}, two);
  cache.shard(5).views.emplace(SkyViewCache::Key{Vec3(0, 0, 0), n}, two);
  // The same point with another normal is another view.
  cache.shard(5).views.emplace(SkyViewCache::Key{Vec3(0, 0, 0), -n}, two);
  EXPECT_EQ(cache.view_count(), 12u);
  EXPECT_EQ(cache.piece_count(), 24u);
  EXPECT_EQ(cache.surfaces(), (std::vector<int>{3, 5}));
  EXPECT_GE(cache.memory_bytes(), 24 * sizeof(SkyViewPiece));
  cache.erase_if(3, [](const SkyViewCache::Key& k) { return k.point.x() >= 4.0; });
  EXPECT_EQ(cache.views(3)->size(), 4u);
  EXPECT_EQ(cache.views(3)->count(SkyViewCache::Key{Vec3(3, 0, 0), n}), 1u);
  cache.erase(5);
  EXPECT_EQ(cache.views(5), nullptr);
  EXPECT_EQ(cache.view_count(), 4u);
  cache.clear();
  EXPECT_EQ(cache.view_count(), 0u);
}

}  // namespace
}  // namespace imrad
