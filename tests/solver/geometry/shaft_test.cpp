// Shaft tests: a false answer must prove that no segment (ray) between the boxes meets the
// obstacle (checked against sampled segments), and the test is exact for boxes, so it is
// true where a segment grazes the obstacle and false just beyond.
#include "solver/geometry/shaft.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

namespace imrad {
namespace {

Box3 box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return Box3(Vec3(x0, y0, z0), Vec3(x1, y1, z1));
}

Vec3 point_in(const Box3& b, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vec3 p;
  for (int k = 0; k < 3; ++k) p[k] = b.min()[k] + u(rng) * (b.max()[k] - b.min()[k]);
  return p;
}

Box3 random_box(std::mt19937& rng, double size) {
  std::uniform_real_distribution<double> c(-3.0, 3.0), s(0.0, size);
  const Vec3 lo(c(rng), c(rng), c(rng));
  return Box3(lo, lo + Vec3(s(rng), s(rng), s(rng)));
}

// A floor receiver, a lamp above it, a table between them.
TEST(Shaft, ATableBetweenALampAndTheFloorIsInTheShaftAndOneBesideItIsNot) {
  const Box3 lamp = box(2, 1.5, 2.5, 2, 1.5, 2.5);
  const Box3 floor = box(0, 0, 0, 4, 3, 0);
  EXPECT_TRUE(segments_between_meet(lamp, floor, box(1.5, 1, 0.74, 2.5, 2, 0.75)));
  // The south wall (y = 0): a segment to its lowest point at y 1..2 is still above z 1.6.
  const Box3 south = box(0, 0, 0, 4, 0, 2.8);
  EXPECT_FALSE(segments_between_meet(lamp, south, box(1.5, 1, 0.74, 2.5, 2, 0.75)));
  // Exact: the segment from the lamp to the wall's corner (0, 0, 0) passes (1.2, 0.9, 1.5).
  EXPECT_TRUE(segments_between_meet(lamp, south, box(1.19, 0.89, 1.49, 1.21, 0.91, 1.51)));
  // Beyond the segment's end the obstacle is out of reach; a ray continued reaches it.
  const Box3 beyond = box(-0.45, -0.35, -0.55, -0.35, -0.25, -0.45);
  EXPECT_FALSE(segments_between_meet(lamp, box(0, 0, 0, 0, 0, 0), beyond));
  EXPECT_TRUE(rays_through_meet(lamp, box(0, 0, 0, 0, 0, 0), beyond));
}

TEST(Shaft, ABeamSweepsTheReceiverAlongItsDirectionOnly) {
  const Box3 floor = box(0, 0, 0, 1, 1, 0);
  const Vec3 up_east = Vec3(1, 0, 1).normalized();
  EXPECT_TRUE(rays_along_meet(floor, up_east, box(2.5, 0.5, 2.0, 2.6, 0.6, 2.1)));
  EXPECT_FALSE(rays_along_meet(floor, up_east, box(-2.5, 0.5, 2.0, -2.4, 0.6, 2.1)));
  EXPECT_FALSE(rays_along_meet(floor, up_east, box(0.2, 0.2, -1.0, 0.4, 0.4, -0.5)));  // below
  EXPECT_FALSE(rays_along_meet(floor, up_east, box(2.5, 1.01, 2.0, 2.6, 2.0, 2.1)));   // aside
}

// Conservative: wherever a sampled segment (or ray) meets the obstacle, the test says so.
TEST(Shaft, EverySampledSegmentThatMeetsTheObstacleIsFound) {
  std::mt19937 rng(7);
  int met = 0, not_met = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Box3 a = random_box(rng, 2.0), b = random_box(rng, 2.0), c = random_box(rng, 0.8);
    const Vec3 d = (point_in(b, rng) - point_in(a, rng)).normalized();
    bool segment = false, ray = false, beam = false;
    for (int k = 0; k < 60; ++k) {
      const Vec3 p = point_in(a, rng), q = point_in(b, rng);
      for (int i = 0; i <= 40; ++i) {
        const double t = i / 40.0;
        segment = segment || c.contains((1 - t) * p + t * q);
        ray = ray || c.contains(p + 6.0 * t * (q - p));
        beam = beam || c.contains(p + 12.0 * t * d);
      }
    }
    if (segment) {
      EXPECT_TRUE(segments_between_meet(a, b, c)) << trial;
    }
    if (ray) {
      EXPECT_TRUE(rays_through_meet(a, b, c)) << trial;
    }
    if (beam) {
      EXPECT_TRUE(rays_along_meet(a, d, c)) << trial;
    }
    (segments_between_meet(a, b, c) ? met : not_met) += 1;
  }
  // Both answers occur, so the loop checked something.
  EXPECT_GT(met, 100);
  EXPECT_GT(not_met, 300);
}

// One segment against a box: exact (the box's closed slabs), so it agrees with a dense
// sampling of the segment wherever the sampling finds it inside, and its "no" is never
// contradicted by one.
TEST(Shaft, ASegmentMeetsABoxExactlyWhenAPointOfItIsInside) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  int met = 0, not_met = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const Box3 c = random_box(rng, 1.5);
    const Vec3 o(u(rng), u(rng), u(rng));
    // Aimed at a point of the box (reached at t = 1), from a third of the time not at all
    // (random direction); stopping before or after it.
    Vec3 d = trial % 3 == 0 ? Vec3(u(rng), u(rng), u(rng)) : Vec3(point_in(c, rng) - o);
    if (trial % 7 == 0) d.x() = 0.0;  // parallel to a slab
    const double t0 = 0.1, t1 = 0.2 + std::abs(u(rng)) / 2.0;
    bool inside = false;
    for (int i = 0; i <= 2000 && !inside; ++i)
      inside = c.contains(o + (t0 + (t1 - t0) * i / 2000.0) * d);
    const bool answer = segment_meets_box(o, d, t0, t1, c);
    if (inside) {
      EXPECT_TRUE(answer) << trial;
    }
    (answer ? met : not_met) += 1;
  }
  EXPECT_GT(met, 1000) << met << " " << not_met;
  EXPECT_GT(not_met, 1000) << met << " " << not_met;
  // Through a face along an axis, stopping short of it, and an infinite reach.
  const Box3 unit = box(0, 0, 0, 1, 1, 1);
  EXPECT_TRUE(segment_meets_box(Vec3(0.5, 0.5, -1.0), Vec3(0, 0, 1), 0.0, 1.0, unit));
  EXPECT_FALSE(segment_meets_box(Vec3(0.5, 0.5, -1.0), Vec3(0, 0, 1), 0.0, 0.99, unit));
  EXPECT_TRUE(segment_meets_box(Vec3(0.5, 0.5, -1.0), Vec3(0, 0, 1), 0.0,
                                std::numeric_limits<double>::infinity(), unit));
  EXPECT_FALSE(segment_meets_box(Vec3(1.5, 0.5, -1.0), Vec3(0, 0, 1), 0.0,
                                 std::numeric_limits<double>::infinity(), unit));
}

// The boxes of a cuboid's six faces (each flat, grown by a margin).
std::vector<Box3> face_boxes(const Vec3& lo, const Vec3& hi, double margin) {
  std::vector<Box3> out;
  for (int axis = 0; axis < 3; ++axis)
    for (const double at : {lo[axis], hi[axis]}) {
      Vec3 a = lo, b = hi;
      a[axis] = b[axis] = at;
      Box3 face(a, b);
      face.min().array() -= margin;
      face.max().array() += margin;
      out.push_back(face);
    }
  return out;
}

TEST(Shaft, TheFacesOfEachBoxOfATableMergeIntoThatBoxAndTheBoxesStayApart) {
  const double margin = 1e-4;
  // A top and four legs, as the data scenes' tables are made.
  std::vector<Box3> faces = face_boxes(Vec3(0.0, 0.0, 0.72), Vec3(1.6, 0.8, 0.76), margin);
  for (const Vec3& corner :
       {Vec3(0.0, 0.0, 0.0), Vec3(1.55, 0.0, 0.0), Vec3(0.0, 0.75, 0.0), Vec3(1.55, 0.75, 0.0)})
    for (const Box3& f : face_boxes(corner, corner + Vec3(0.05, 0.05, 0.72), margin))
      faces.push_back(f);
  ASSERT_EQ(faces.size(), 30u);
  const std::vector<Box3> merged = merge_boxes(faces);
  ASSERT_EQ(merged.size(), 5u);
  // Each is one piece's box (to the margin), and every face lies in one of them.
  const Box3 top(Vec3(0.0, 0.0, 0.72), Vec3(1.6, 0.8, 0.76));
  EXPECT_TRUE(std::any_of(merged.begin(), merged.end(), [&](const Box3& b) {
    return (b.min() - top.min()).cwiseAbs().maxCoeff() <= 1.01 * margin &&
           (b.max() - top.max()).cwiseAbs().maxCoeff() <= 1.01 * margin;
  }));
  for (const Box3& f : faces)
    EXPECT_TRUE(
        std::any_of(merged.begin(), merged.end(), [&](const Box3& b) { return b.contains(f); }));
  // Two bars crossing stay two boxes: their union is mostly empty.
  const std::vector<Box3> cross = {box(0, 0.95, 0, 2, 1.05, 0.1), box(0.95, 0, 0, 1.05, 2, 0.1)};
  EXPECT_EQ(merge_boxes(cross).size(), 2u);
}

}  // namespace
}  // namespace imrad
