// Occluder culling: a true answer must prove that every segment between the two polygons
// meets a blocker (checked against sampled segments and Embree), and it must find the wall
// between two closed rooms, while a room's own surfaces, or a wall with an opening, are not
// separated.
#include "solver/geometry/occluder_culling.hpp"

#include <gtest/gtest.h>

#include <random>

#include "solver/raycast/ray_caster.hpp"
#include "solver/shooting/emitter_sources.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

Polygon quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return {a, b, c, d};
}

// A closed box room [x0, x1] × [0, 4] × [0, 2.8], faces pointing in: floor, ceiling, walls.
std::vector<Polygon> room(double x0, double x1) {
  const double y = 4.0, h = 2.8;
  return {quad({x0, 0, 0}, {x1, 0, 0}, {x1, y, 0}, {x0, y, 0}),
          quad({x0, 0, h}, {x0, y, h}, {x1, y, h}, {x1, 0, h}),
          quad({x0, 0, 0}, {x0, y, 0}, {x0, y, h}, {x0, 0, h}),   // west, faces +x
          quad({x1, 0, 0}, {x1, 0, h}, {x1, y, h}, {x1, y, 0}),   // east, faces −x
          quad({x0, 0, 0}, {x0, 0, h}, {x1, 0, h}, {x1, 0, 0}),   // south
          quad({x0, y, 0}, {x1, y, 0}, {x1, y, h}, {x0, y, h})};  // north
}

constexpr double kTol = 1e-6;

TEST(OccluderCulling, TheRoomNextDoorIsSeparatedAndTheSameRoomIsNot) {
  std::vector<Polygon> blockers = room(0, 6);
  const std::vector<Polygon> second = room(7, 13);
  blockers.insert(blockers.end(), second.begin(), second.end());
  const OccluderCulling culling(blockers, kTol);
  const Polygon& west_1 = blockers[2];
  const Polygon& floor_1 = blockers[0];
  const Polygon& floor_2 = second[0];
  const Polygon& north_1 = blockers[5];
  // Office 1's west wall faces office 2's floor (no plane culls the pair); office 1's east
  // wall meets every segment, though both touch its edges.
  EXPECT_TRUE(culling.separates(west_1, floor_2));
  EXPECT_TRUE(culling.separates(floor_2, west_1));
  EXPECT_TRUE(culling.separates(north_1, floor_2));  // touches the east wall's plane
  EXPECT_TRUE(culling.separates(Polygon{Vec3(3, 2, 2.5)}, floor_2));  // a lamp in room 1
  EXPECT_FALSE(culling.separates(west_1, floor_1));
  EXPECT_FALSE(culling.separates(Polygon{Vec3(3, 2, 2.5)}, floor_1));
  EXPECT_TRUE(culling.separates_all({west_1, north_1}, {floor_2, second[1]}));
  EXPECT_FALSE(culling.separates_all({west_1, north_1}, {floor_2, floor_1}));
}

TEST(OccluderCulling, AnOpeningOrATooSmallWallLetsLightThrough) {
  // A wall at x = 1 from y −1 to 1, z 0 to 2; an emitter at x = 0, a receiver at x = 2.
  const Polygon emitter = quad({0, -0.5, 0.5}, {0, 0.5, 0.5}, {0, 0.5, 1.5}, {0, -0.5, 1.5});
  const Polygon receiver = quad({2, -0.5, 0.5}, {2, -0.5, 1.5}, {2, 0.5, 1.5}, {2, 0.5, 0.5});
  const Polygon wall = quad({1, -1, 0}, {1, -1, 2}, {1, 1, 2}, {1, 1, 0});
  EXPECT_TRUE(OccluderCulling({wall}, kTol).separates(emitter, receiver));
  // The same wall in two pieces (a seam at y = 0): no single piece covers every crossing.
  const Polygon left = quad({1, -1, 0}, {1, -1, 2}, {1, 0, 2}, {1, 0, 0});
  const Polygon right = quad({1, 0, 0}, {1, 0, 2}, {1, 1, 2}, {1, 1, 0});
  EXPECT_FALSE(OccluderCulling({left, right}, kTol).separates(emitter, receiver));
  // A wall short of the top: segments pass above it.
  const Polygon low = quad({1, -1, 0}, {1, -1, 1.2}, {1, 1, 1.2}, {1, 1, 0});
  EXPECT_FALSE(OccluderCulling({low}, kTol).separates(emitter, receiver));
  // A blocker in the receiver's own plane is where segments end, not one they cross.
  const Polygon in_plane = quad({2, -2, 0}, {2, -2, 2}, {2, 2, 2}, {2, 2, 0});
  EXPECT_FALSE(OccluderCulling({in_plane}, kTol).separates(emitter, receiver));
  // Only the largest blockers are tried.
  EXPECT_FALSE(OccluderCulling({in_plane, wall}, kTol, 1).separates(emitter, receiver));
}

Vec3 point_in(const Polygon& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Barycentric on a random fan triangle (areas are not weighted: coverage is what matters).
  std::uniform_int_distribution<std::size_t> tri(1, p.size() - 2);
  const std::size_t i = tri(rng);
  double s = u(rng), t = u(rng);
  if (s + t > 1.0) {
    s = 1.0 - s;
    t = 1.0 - t;
  }
  return p[0] + s * (p[i] - p[0]) + t * (p[i + 1] - p[0]);
}

Polygon random_quad(std::mt19937& rng, const Vec3& centre, double size) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec3 e1(u(rng), u(rng), u(rng)), e2(u(rng), u(rng), u(rng));
  e1.normalize();
  e2 = (e2 - e2.dot(e1) * e1).normalized();
  std::uniform_real_distribution<double> s(0.1 * size, size);
  const double a = s(rng), b = s(rng);
  return quad(centre - a * e1 - b * e2, centre + a * e1 - b * e2, centre + a * e1 + b * e2,
              centre - a * e1 + b * e2);
}

// Conservative: wherever it answers "separated", every sampled segment is blocked (by Embree,
// at float precision, so crossings within 1e-4 of an edge are not sampled).
TEST(OccluderCulling, EverySampledSegmentOfASeparatedPairIsBlocked) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> c(-1.0, 1.0);
  int separated = 0, not_separated = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const Polygon a = random_quad(rng, Vec3(-2.0 + c(rng), c(rng), c(rng)), 0.8);
    const Polygon b = random_quad(rng, Vec3(2.0 + c(rng), c(rng), c(rng)), 0.8);
    std::vector<Polygon> blockers{
        random_quad(rng, Vec3(0.3 * c(rng), 0.3 * c(rng), 0.3 * c(rng)), 2.5),
        random_quad(rng, Vec3(c(rng), c(rng), c(rng)), 1.0)};
    const OccluderCulling culling(blockers, kTol);
    if (!culling.separates(a, b)) {
      ++not_separated;
      continue;
    }
    ++separated;
    const auto caster = make_embree_ray_caster(blockers);
    for (int k = 0; k < 200; ++k) {
      const Vec3 p = point_in(a, rng), q = point_in(b, rng);
      const ShadowRay ray{p, q - p, 1e-6, 1.0 - 1e-6};
      if (!caster->occluded(ray)) {
        // Only a crossing at an edge, within float precision, may slip through.
        bool near_edge = false;
        for (const Polygon& o : blockers) {
          const Vec3 n = polygon_normal(o);
          const double dp = n.dot(p - o[0]), dq = n.dot(q - o[0]);
          if (dp * dq >= 0.0) continue;
          const Vec3 x = p + (q - p) * (dp / (dp - dq));
          for (std::size_t e = 0; e < o.size(); ++e) {
            const Vec3 edge = o[(e + 1) % o.size()] - o[e];
            near_edge = near_edge || (x - o[e]).cross(edge).norm() / edge.norm() < 1e-4;
          }
        }
        ASSERT_TRUE(near_edge) << "trial " << trial << ": a segment of a separated pair passes";
      }
    }
  }
  // Both answers occur often enough for the check to mean something.
  EXPECT_GT(separated, 100);
  EXPECT_GT(not_separated, 100);
}

// The shot's culling: a receiver in the room next door gets nothing to evaluate.
TEST(OccluderCulling, EmitterIlluminanceCullsTheRoomNextDoor) {
  std::vector<Polygon> blockers = room(0, 6);
  const std::vector<Polygon> second = room(7, 13);
  blockers.insert(blockers.end(), second.begin(), second.end());
  const auto caster = make_embree_ray_caster(blockers);
  const OccluderCulling culling(blockers, kTol);
  auto tree = std::make_shared<EmitterSurfaceTree>();
  tree->surface_id = 0;
  tree->pieces = {blockers[2]};
  tree->normal = polygon_normal(blockers[2]);
  tree->abs_flux_lm = tree->flux_lm = 100.0;
  EmitterSet set;
  set.surfaces.push_back(tree);
  VisibilitySettings visibility;
  visibility.ray_epsilon_m = kTol;
  CullCounters cull;
  const Vec3 up(0, 0, 1);
  EXPECT_FALSE(EmitterIlluminance(set, 1, up, {second[0]}, -1, *caster, visibility, {}, cull)
                   .nothing_reaches());
  EXPECT_TRUE(
      EmitterIlluminance(set, 1, up, {second[0]}, -1, *caster, visibility, {}, cull, &culling)
          .nothing_reaches());
  EXPECT_FALSE(
      EmitterIlluminance(set, 1, up, {blockers[0]}, -1, *caster, visibility, {}, cull, &culling)
          .nothing_reaches());
}

}  // namespace
}  // namespace imrad
