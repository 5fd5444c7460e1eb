#include "solver/kernels/luminaire_kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

TEST(LuminaireKernel, InverseSquareCosineLawAtManyPoints) {
  // Isotropic 250 cd: E = I cos θ / d² exactly (only rounding differs).
  const PointLuminaire lum{Vec3(0.3, -0.2, 2.5), LuminaireFrame(-Vec3::UnitZ(), 0.0),
                           IntensityDistribution(isotropic_photometry(250.0)), 180.0};
  testing::EmptyRayCaster rays;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 200; ++k) {
    const Vec3 n = Vec3(u(rng), u(rng), u(rng)).normalized();
    const Vec3 p(u(rng), u(rng), u(rng) * 0.5);
    double lux = -1.0;
    std::uint64_t shadow = 0;
    luminaire_illuminance(lum, std::span<const Vec3>(&p, 1), n, rays, 1e-6,
                          std::span<double>(&lux, 1), shadow);
    const Vec3 d = lum.position - p;
    const double expected = std::max(0.0, 250.0 * n.dot(d.normalized()) / d.squaredNorm());
    EXPECT_NEAR(lux, expected, 1e-12 * std::max(1.0, expected));
  }
}

TEST(LuminaireKernel, LambertianPeakAtNadir) {
  // I(γ) = I0 cos γ: at a point offset by angle γ on a horizontal floor,
  // E = I0 cos γ · cos γ / d² with d = h / cos γ, i.e. I0 cos⁴γ / h².
  const double i0 = 800.0, h = 2.0;
  const PointLuminaire lum{Vec3(0, 0, h), LuminaireFrame(-Vec3::UnitZ(), 0.0),
                           IntensityDistribution(lambertian_photometry(i0)), 90.0};
  testing::EmptyRayCaster rays;
  for (double gamma_deg : {0.0, 10.0, 35.0, 60.0, 80.0}) {
    const double g = gamma_deg * M_PI / 180.0;
    const Vec3 p(h * std::tan(g), 0, 0);
    double lux = 0.0;
    std::uint64_t shadow = 0;
    luminaire_illuminance(lum, std::span<const Vec3>(&p, 1), Vec3::UnitZ(), rays, 1e-6,
                          std::span<double>(&lux, 1), shadow);
    const double expected = i0 * std::pow(std::cos(g), 4) / (h * h);
    // The built-in Lambertian table is interpolated linearly between tabulated angles.
    EXPECT_NEAR(lux, expected, 2e-4 * i0 / (h * h)) << "gamma " << gamma_deg;
  }
}

TEST(LuminaireKernel, OccluderCastsUmbra) {
  const auto caster = make_embree_ray_caster({testing::rect_z(-0.5, -0.5, 0.5, 0.5, 1.0, true)});
  const PointLuminaire lum{Vec3(0, 0, 2), LuminaireFrame(-Vec3::UnitZ(), 0.0),
                           IntensityDistribution(isotropic_photometry(1000.0)), 180.0};
  std::vector<Vec3> points = {Vec3(0, 0, 0), Vec3(0.9, 0.9, 0), Vec3(0.99, 0, 0), Vec3(1.01, 0, 0),
                              Vec3(1.5, 1.5, 0)};
  std::vector<double> lux(points.size());
  std::uint64_t shadow = 0;
  luminaire_illuminance(lum, points, Vec3::UnitZ(), *caster, 1e-6, lux, shadow);
  // The umbra is the 2 × 2 m square |x|,|y| < 1 (similar triangles, factor 2).
  EXPECT_EQ(lux[0], 0.0);
  EXPECT_EQ(lux[1], 0.0);
  EXPECT_EQ(lux[2], 0.0);
  EXPECT_NEAR(lux[3], 1000.0 * 2.0 / std::pow(1.01 * 1.01 + 4.0, 1.5), 1e-9);
  EXPECT_GT(lux[4], 0.0);
  EXPECT_EQ(caster->rays_cast(), 5u);
}

TEST(LuminaireKernel, MaxLitGammaOfDownlightTable) {
  EXPECT_DOUBLE_EQ(max_lit_gamma_deg(IntensityDistribution(isotropic_photometry(1.0))), 180.0);
  EXPECT_LE(max_lit_gamma_deg(IntensityDistribution(lambertian_photometry(1.0))), 90.0 + 1e-9);
}

}  // namespace
}  // namespace imrad
