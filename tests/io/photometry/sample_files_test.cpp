// The sample photometry written by data/generate_photometry.py.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/input_error.hpp"
#include "io/photometry/photometry_loader.hpp"
#include "solver/photometry/intensity_distribution.hpp"

namespace imrad {
namespace {

std::string sample(const std::string& name) {
  return std::string(IMRAD_SOURCE_DIR) + "/data/photometry/" + name;
}

// The generator scales each table so its interpolant carries the intended flux exactly, then
// prints values rounded to 0.1 cd (0.01 cd/klm); that rounding moves the flux < 0.01 %.
constexpr double kRoundingTolerance = 5e-4;

TEST(PhotometrySampleFiles, NarrowDownlightIsRotationallySymmetricAndCarriesItsLumens) {
  const PhotometricData d = load_photometry_file(sample("downlight_narrow.ies"));
  EXPECT_EQ(d.c_deg.size(), 1u);
  ASSERT_EQ(d.gamma_deg.size(), 37u);
  EXPECT_DOUBLE_EQ(d.gamma_deg.back(), 90.0);
  EXPECT_DOUBLE_EQ(d.declared_lumens, 2500.0);
  EXPECT_NE(d.description.find("downlight"), std::string::npos) << d.description;
  const IntensityDistribution dist(d);
  // LED luminaire with LOR 100 %: its flux is the declared lamp flux.
  EXPECT_NEAR(dist.total_flux_lm(), 2500.0, kRoundingTolerance * 2500.0);
  // Narrow beam: half the peak intensity near 30° (cos^5 gives 29.6°).
  const double peak = dist.candela(0, 0);
  EXPECT_DOUBLE_EQ(dist.max_candela(), peak);
  EXPECT_GT(dist.candela(0, 27.5), 0.5 * peak);
  EXPECT_LT(dist.candela(0, 32.5), 0.5 * peak);
  EXPECT_EQ(dist.candela(0, 95), 0.0);
}

TEST(PhotometrySampleFiles, WideDiffuserExpandsItsQuadrantAndCarriesLorTimesLampFlux) {
  const PhotometricData d = load_photometry_file(sample("diffuser_wide.ldt"));
  ASSERT_EQ(d.c_deg.size(), 25u);  // Isym 4: C0..C90 stored, 0..360 in 15° steps expanded
  ASSERT_EQ(d.gamma_deg.size(), 19u);
  EXPECT_DOUBLE_EQ(d.c_deg.back(), 360.0);
  EXPECT_DOUBLE_EQ(d.declared_lumens, 4000.0);
  const std::size_t n = d.c_deg.size() - 1;  // 24 planes per turn
  for (std::size_t ic = 0; ic <= n / 2; ++ic) {
    for (std::size_t ig = 0; ig < d.gamma_deg.size(); ++ig) {
      const double v = d.at(ic, ig);
      EXPECT_EQ(d.at(n / 2 - ic, ig), v);  // I(180 − C)
      EXPECT_EQ(d.at(n / 2 + ic, ig), v);  // I(180 + C)
      EXPECT_EQ(d.at(n - ic, ig), v);      // I(360 − C)
    }
  }
  const IntensityDistribution dist(d);
  // The file's LORL is 85 % of a 4000 lm lamp.
  EXPECT_NEAR(dist.total_flux_lm(), 0.85 * 4000.0, kRoundingTolerance * 3400.0);
  EXPECT_EQ(dist.candela(30, 120), 0.0);  // recessed: no uplight
  // Batwing: more intensity at 30° than straight down.
  EXPECT_GT(dist.candela(0, 30), dist.candela(0, 0));
}

TEST(PhotometrySampleFiles, WallWasherIsBilateralAndThrowsTowardsC0) {
  const PhotometricData d = load_photometry_file(sample("wallwasher_asym.ies"));
  ASSERT_EQ(d.c_deg.size(), 37u);  // 0..180 in 10° steps mirrored to 0..360
  ASSERT_EQ(d.gamma_deg.size(), 19u);
  EXPECT_DOUBLE_EQ(d.declared_lumens, 3300.0);
  for (std::size_t ic = 0; ic < d.c_deg.size(); ++ic) {
    for (std::size_t ig = 0; ig < d.gamma_deg.size(); ++ig) {
      EXPECT_EQ(d.at(36 - ic, ig), d.at(ic, ig));  // I(360 − C) = I(C)
    }
  }
  const IntensityDistribution dist(d);
  EXPECT_NEAR(dist.total_flux_lm(), 0.75 * 3300.0, kRoundingTolerance * 2475.0);  // LOR 75 %
  EXPECT_GT(dist.candela(0, 55), 3.0 * dist.candela(180, 55));
  EXPECT_NEAR(dist.candela(40, 50), dist.candela(320, 50), 1e-9);
}

TEST(PhotometrySampleFiles, LoaderRejectsUnknownExtensionsAndMissingFiles) {
  try {
    load_photometry_file("lamp.txt");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lamp.txt"), std::string::npos) << e.what();
  }
  try {
    load_photometry_file(sample("does_not_exist.IES"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does_not_exist.IES"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace imrad
