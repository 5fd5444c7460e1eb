// Sky views (solver/kernels/sky_view.hpp, sky_view_cache.hpp): what a point sees of the sky
// through portals, kept so that a new sky is summed without rays. The view must not depend on
// the sky it was recorded under, and its 8-byte pieces must keep directions and the horizon.
#include "solver/kernels/sky_view.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "solver/kernels/polygon_form_factor.hpp"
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
    EXPECT_EQ(sky_view_ground(p), ground);
    EXPECT_FALSE(sky_view_blocked(p));
    EXPECT_FLOAT_EQ(p.weight_sr, 0.25f);
    SkyViewPiece q = p;
    set_sky_view_blocked(q, true);
    EXPECT_TRUE(sky_view_blocked(q));
    EXPECT_EQ(sky_view_ground(q), ground);
    EXPECT_EQ(sky_view_direction(q), sky_view_direction(p));
  }
  // 2 × 15 bits over the octahedron's [-1, 1]²: half a cell's diagonal is 4.3e-5, up to ~3×
  // that in angle where the map stretches most (a piece spans ~0.03 rad).
  std::cout << "[ measured ] worst direction error " << worst_rad << " rad\n";
  EXPECT_LT(worst_rad, 1.6e-4);
}

TEST(SkyView, GroundPiecesTakeTheGroundsLuminanceAtAnyDirection) {
  const SkyModel sky = make_sky_model(sunny(30, 180));
  // A sky piece quantised onto (or just under) the horizon is still sky; a ground piece is
  // ground wherever it points.
  const std::vector<SkyViewPiece> ground{make_sky_view_piece(Vec3(0, -1, 0), 0.5, true)};
  EXPECT_DOUBLE_EQ(sky_view_illuminance_lux(ground, sky), 0.5 * sky.ground_luminance_cd_m2());
  const Vec3 horizon(0, -1, 0);
  const std::vector<SkyViewPiece> low_sky{make_sky_view_piece(horizon, 0.5, false)};
  // Within the direction's quantum (1.6e-4 rad) times the indicatrix's gradient there (~2/rad).
  EXPECT_NEAR(sky_view_illuminance_lux(low_sky, sky), 0.5 * sky.luminance_cd_m2(horizon),
              4e-4 * 0.5 * sky.luminance_cd_m2(horizon));
  // A blocked piece gives nothing.
  std::vector<SkyViewPiece> blocked = low_sky;
  set_sky_view_blocked(blocked[0], true);
  EXPECT_EQ(sky_view_illuminance_lux(blocked, sky), 0.0);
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
  }
  // The post outside blocks part of the floor's view: its pieces are kept, flagged; casting
  // their rays again without the post unblocks them, and gives what a fresh view gives.
  SkyCounters counters;
  std::vector<SkyViewPiece> view;
  portal_sky_view(points[0].first, points[0].second, *caster, settings, portals, counters, view);
  const auto blocked = [](const std::vector<SkyViewPiece>& v) {
    return std::count_if(v.begin(), v.end(),
                         [](const SkyViewPiece& p) { return sky_view_blocked(p); });
  };
  EXPECT_GT(blocked(view), 0);
  std::vector<Polygon> without_post = room();
  without_post.pop_back();
  const auto open = make_embree_ray_caster(without_post);
  // Limited to the rays that meet the post's box, the re-trace casts fewer rays and flags the
  // same pieces as casting them all.
  std::vector<SkyViewPiece> limited = view;
  const auto blocked_by_post = blocked(view);
  Box3 post_box;
  const std::vector<Polygon> with_post = room();
  for (const Vec3& v : with_post.back()) post_box.extend(v);
  post_box.min().array() -= 1e-6;
  post_box.max().array() += 1e-6;
  SkyCounters limited_counters;
  retrace_sky_view(points[0].first, *open, settings, limited, limited_counters,
                   std::span<const Box3>(&post_box, 1));
  retrace_sky_view(points[0].first, *open, settings, view, counters);
  EXPECT_EQ(blocked(view), 0);
  EXPECT_LT(limited_counters.sky_rays, view.size());
  EXPECT_GE(limited_counters.sky_rays,
            static_cast<std::uint64_t>(blocked_by_post));  // those at least
  ASSERT_EQ(limited.size(), view.size());
  for (std::size_t i = 0; i < view.size(); ++i) EXPECT_EQ(limited[i].code, view[i].code);
  std::vector<SkyViewPiece> fresh;
  portal_sky_view(points[0].first, points[0].second, *open, settings, portals, counters, fresh);
  ASSERT_EQ(view.size(), fresh.size());
  for (std::size_t i = 0; i < view.size(); ++i) {
    EXPECT_EQ(view[i].code, fresh[i].code);
    EXPECT_EQ(view[i].weight_sr, fresh[i].weight_sr);
  }
}

TEST(SkyView, AnUnblockedViewUnderAUniformSkyIsTheWindowsFormFactor) {
  // Without the post, a floor point sees the whole window above its horizon: under a uniform
  // sky E = T L π F(window), whatever pieces the window was split into (form factors add).
  std::vector<Polygon> walls = room();
  walls.pop_back();
  const auto caster = make_embree_ray_caster(walls);
  const Polygon window = wall_y0(1, 0.9, 3, 2.2);
  const std::vector<PortalOpening> portals{PortalOpening{window, Vec3::UnitY(), 0.8}};
  SkySpec uniform;
  uniform.type = 0;
  uniform.diffuse_horizontal_lux = 10000.0;
  const SkyModel sky = make_sky_model(uniform);
  for (const Vec3& p : {Vec3(2, 1.5, 0.001), Vec3(0.5, 2.5, 0.001), Vec3(3.5, 0.3, 0.001)}) {
    SkyCounters counters;
    std::vector<SkyViewPiece> view;
    portal_sky_view(p, Vec3::UnitZ(), *caster, SkySampling{}, portals, counters, view);
    EXPECT_EQ(view.size(), counters.portal_pieces);  // nothing blocks
    const double expected = 0.8 * sky.zenith_luminance_cd_m2() * M_PI *
                            point_polygon_form_factor(p, Vec3::UnitZ(), window);
    // The weights are floats (6e-8 relative each).
    EXPECT_NEAR(sky_view_illuminance_lux(view, sky), expected, 1e-6 * expected);
  }
}

TEST(SkyViewCache, KeepsViewsPerSurfaceAndDropsThemOnRequest) {
  SkyViewCache cache;
  const Vec3 n = Vec3::UnitZ();
  const std::vector<SkyViewPiece> two{make_sky_view_piece(Vec3(0, -1, 1).normalized(), 0.1, false),
                                      make_sky_view_piece(Vec3(0, -1, -1).normalized(), 0.2, true)};
  for (int i = 0; i < 10; ++i)
    ASSERT_NE(cache.record(cache.shard(3), SkyViewCache::Key{Vec3(i, 0, 0), n}, two), nullptr);
  ASSERT_NE(cache.record(cache.shard(5), SkyViewCache::Key{Vec3(0, 0, 0), n}, two), nullptr);
  // A point that has a view keeps it.
  EXPECT_EQ(cache.record(cache.shard(5), SkyViewCache::Key{Vec3(0, 0, 0), n}, two), nullptr);
  // The same point with another normal is another view.
  ASSERT_NE(cache.record(cache.shard(5), SkyViewCache::Key{Vec3(0, 0, 0), -n}, two), nullptr);
  EXPECT_EQ(cache.view_count(), 12u);
  EXPECT_EQ(cache.piece_count(), 24u);
  EXPECT_EQ(cache.surfaces(), (std::vector<int>{3, 5}));
  EXPECT_GE(cache.memory_bytes(), 24 * sizeof(SkyViewPiece));
  cache.erase(5);
  EXPECT_EQ(cache.views(5), nullptr);
  EXPECT_EQ(cache.views(3)->size(), 10u);
  EXPECT_EQ(cache.views(3)->count(SkyViewCache::Key{Vec3(3, 0, 0), n}), 1u);
  EXPECT_EQ(cache.view_count(), 10u);
  EXPECT_EQ(cache.piece_count(), 20u);
  cache.clear();
  EXPECT_EQ(cache.view_count(), 0u);
  EXPECT_EQ(cache.piece_count(), 0u);
}

TEST(SkyViewCache, KeepsNoViewPastItsBudget) {
  SkyViewCache cache(5);
  const std::vector<SkyViewPiece> two(2, make_sky_view_piece(Vec3::UnitZ(), 0.1, false));
  SkyViewCache::Shard& shard = cache.shard(0);
  EXPECT_NE(cache.record(shard, SkyViewCache::Key{Vec3(0, 0, 0), Vec3::UnitZ()}, two), nullptr);
  EXPECT_NE(cache.record(shard, SkyViewCache::Key{Vec3(1, 0, 0), Vec3::UnitZ()}, two), nullptr);
  EXPECT_EQ(cache.record(shard, SkyViewCache::Key{Vec3(2, 0, 0), Vec3::UnitZ()}, two), nullptr);
  EXPECT_EQ(cache.piece_count(), 4u);
  // Room again once views are dropped.
  cache.erase(0);
  SkyViewCache::Shard& again = cache.shard(0);
  EXPECT_NE(cache.record(again, SkyViewCache::Key{Vec3(2, 0, 0), Vec3::UnitZ()}, two), nullptr);
  EXPECT_EQ(cache.view_count(), 1u);
  EXPECT_EQ(cache.piece_count(), 2u);
}

}  // namespace
}  // namespace imrad
