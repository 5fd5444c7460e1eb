#include "solver/kernels/visible_form_factor.hpp"

#include <gtest/gtest.h>

#include "solver/kernels/polygon_form_factor.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

using testing::rect_z;

TEST(VisibleFormFactor, UnoccludedEqualsLambert) {
  testing::EmptyRayCaster rays;
  const Polygon emitter = rect_z(-0.5, -0.5, 0.5, 0.5, 2.0, false);
  VisibilityCounters counters;
  const double ff = visible_form_factor(Vec3::Zero(), Vec3::UnitZ(), emitter, -Vec3::UnitZ(), rays,
                                        VisibilitySettings{}, counters);
  EXPECT_DOUBLE_EQ(ff, point_polygon_form_factor(Vec3::Zero(), Vec3::UnitZ(), emitter));
}

TEST(VisibleFormFactor, UmbraIsZero) {
  // A plate twice the emitter's size half-way between: the point sees none of the emitter.
  const Polygon emitter = rect_z(-0.5, -0.5, 0.5, 0.5, 2.0, false);
  const auto caster = make_embree_ray_caster({emitter, rect_z(-1, -1, 1, 1, 1.0, true)});
  VisibilityCounters counters;
  EXPECT_EQ(visible_form_factor(Vec3::Zero(), Vec3::UnitZ(), emitter, -Vec3::UnitZ(), *caster,
                                VisibilitySettings{}, counters),
            0.0);
}

TEST(VisibleFormFactor, HalfHiddenEmitterGivesTheVisibleHalf) {
  // An occluder just below the emitter hides its x < 0 half exactly; the answer is Lambert's
  // formula on the x > 0 half. The 4-ray subdivision resolves the shadow boundary to
  // finest_ratio of the distance, so allow 2% of the visible half.
  const Polygon emitter = rect_z(-0.5, -0.5, 0.5, 0.5, 2.0, false);
  const auto caster = make_embree_ray_caster({emitter, rect_z(-0.6, -0.6, 0.0, 0.6, 1.999, true)});
  VisibilityCounters counters;
  const Vec3 p(0, 0, 0);
  const double visible = visible_form_factor(p, Vec3::UnitZ(), emitter, -Vec3::UnitZ(), *caster,
                                             VisibilitySettings{}, counters);
  // Seen from (0,0,0), the occluder edge x = 0 at z = 1.999 projects to x = 0 on the emitter.
  const double expected =
      point_polygon_form_factor(p, Vec3::UnitZ(), rect_z(0, -0.5, 0.5, 0.5, 2.0, false));
  EXPECT_NEAR(visible, expected, 0.02 * expected);
  EXPECT_GT(counters.pieces_split, 0u);
}

}  // namespace
}  // namespace imrad
