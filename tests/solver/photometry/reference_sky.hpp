#pragma once
// An independent, brute-force rendering of the sky formulas for tests: the CIE S 011 table
// written as its gradation and indicatrix groups (Table 1's layout, not SkyModel's flat list),
// and fine midpoint sums in altitude × azimuth.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>

#include "solver/geometry/vec.hpp"

namespace imrad::testing {

inline constexpr double kPi = std::numbers::pi;

struct ReferenceSky {
  int type = 1;  // 1..15, 0 uniform, -1 overcast 1955
  double sun_altitude_deg = 30.0, sun_azimuth_deg = 180.0;

  static Vec3 direction(double altitude_rad, double azimuth_rad) {
    return Vec3(std::sin(azimuth_rad) * std::cos(altitude_rad),
                std::cos(azimuth_rad) * std::cos(altitude_rad), std::sin(altitude_rad));
  }

  // CIE S 011 Table 1: type -> (gradation group I..VI, indicatrix group 1..6).
  static constexpr std::array<std::array<int, 2>, 15> kGroups = {{{1, 1},
                                                                  {1, 2},
                                                                  {2, 1},
                                                                  {2, 2},
                                                                  {3, 1},
                                                                  {3, 2},
                                                                  {3, 3},
                                                                  {3, 4},
                                                                  {4, 2},
                                                                  {4, 3},
                                                                  {4, 4},
                                                                  {5, 4},
                                                                  {5, 5},
                                                                  {6, 5},
                                                                  {6, 6}}};
  static constexpr std::array<std::array<double, 2>, 6> kGradation = {
      {{4.0, -0.70}, {1.1, -0.80}, {0.0, -1.00}, {-1.0, -0.55}, {-1.0, -0.32}, {-1.0, -0.15}}};
  static constexpr std::array<std::array<double, 3>, 6> kIndicatrix = {{{0.0, -1.0, 0.00},
                                                                        {2.0, -1.5, 0.15},
                                                                        {5.0, -2.5, 0.30},
                                                                        {10.0, -3.0, 0.45},
                                                                        {16.0, -3.0, 0.30},
                                                                        {24.0, -2.8, 0.15}}};

  std::array<double, 5> abcde() const {
    const auto& g = kGroups[static_cast<std::size_t>(type - 1)];
    const auto& grad = kGradation[static_cast<std::size_t>(g[0] - 1)];
    const auto& ind = kIndicatrix[static_cast<std::size_t>(g[1] - 1)];
    return {grad[0], grad[1], ind[0], ind[1], ind[2]};
  }

  // Unnormalised luminance of the sky (altitude >= 0); only ratios matter.
  double relative(const Vec3& dir) const {
    const double sin_alt = std::max(0.0, dir.z());
    if (type == 0) return 1.0;
    if (type == -1) return (1.0 + 2.0 * sin_alt) / 3.0;
    const auto [a, b, c, d, e] = abcde();
    const Vec3 sun = direction(sun_altitude_deg * kPi / 180.0, sun_azimuth_deg * kPi / 180.0);
    const double chi = std::acos(std::clamp(dir.dot(sun), -1.0, 1.0));
    const double zs = kPi / 2 - sun_altitude_deg * kPi / 180.0;
    const auto f = [c = c, d = d, e = e](double x) {  // clang 14 cannot capture bindings
      return 1.0 + c * (std::exp(d * x) - std::exp(d * kPi / 2)) + e * std::cos(x) * std::cos(x);
    };
    const double phi = sin_alt > 0.0 ? 1.0 + a * std::exp(b / sin_alt) : 1.0;
    return f(chi) * phi / (f(zs) * (1.0 + a * std::exp(b)));
  }

  // Midpoint sum of g(dir) · cos(alt) d alt d az over the upper hemisphere.
  static double integrate_sky(const std::function<double(const Vec3&)>& g, int n_alt, int n_az) {
    const double d_alt = kPi / 2 / n_alt, d_az = 2 * kPi / n_az;
    double sum = 0.0;
    for (int i = 0; i < n_alt; ++i) {
      const double alt = (i + 0.5) * d_alt;
      double row = 0.0;
      for (int j = 0; j < n_az; ++j) row += g(direction(alt, (j + 0.5) * d_az));
      sum += row * std::cos(alt);
    }
    return sum * d_alt * d_az;
  }

  // ∫ L_rel cos Z dω, so L_zenith = E_dh / horizontal_integral.
  double horizontal_integral(int n_alt = 1200, int n_az = 4800) const {
    return integrate_sky([this](const Vec3& dir) { return relative(dir) * dir.z(); }, n_alt, n_az);
  }
};

}  // namespace imrad::testing
