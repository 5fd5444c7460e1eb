#include "solver/photometry/intensity_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace imrad {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Checks the invariants the interpolation relies on; the loaders guarantee them for files, so a
// violation is a programming error, not bad input.
void validate(const PhotometricData& d) {
  if (d.c_deg.empty() || d.gamma_deg.size() < 2) {
    throw std::invalid_argument("photometric table needs >= 1 C angle and >= 2 gamma angles");
  }
  if (d.candela.size() != d.c_deg.size() * d.gamma_deg.size()) {
    throw std::invalid_argument("photometric table: candela count != C angles x gamma angles");
  }
  for (std::size_t i = 1; i < d.c_deg.size(); ++i) {
    if (!(d.c_deg[i] > d.c_deg[i - 1])) {
      throw std::invalid_argument("photometric table: C angles must ascend strictly");
    }
  }
  if (d.c_deg.back() - d.c_deg.front() > 360.0) {
    throw std::invalid_argument("photometric table: C angles span more than 360 degrees");
  }
  for (std::size_t i = 1; i < d.gamma_deg.size(); ++i) {
    if (!(d.gamma_deg[i] > d.gamma_deg[i - 1])) {
      throw std::invalid_argument("photometric table: gamma angles must ascend strictly");
    }
  }
  if (d.gamma_deg.front() < 0.0 || d.gamma_deg.back() > 180.0) {
    throw std::invalid_argument("photometric table: gamma angles must lie in [0, 180]");
  }
  for (double v : d.candela) {
    if (!(v >= 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument("photometric table: candela must be finite and >= 0");
    }
  }
}

// Interval [i, i+1] of an ascending table holding x (clamped to the table), with the weight of
// node i+1.
struct Bracket {
  std::size_t i;
  double t;
};

Bracket bracket(const std::vector<double>& nodes, double x) {
  const std::size_t n = nodes.size();
  if (x <= nodes.front()) return {0, 0.0};
  if (x >= nodes.back()) return {n - 2, 1.0};
  const auto it = std::upper_bound(nodes.begin(), nodes.end(), x);
  const auto i = static_cast<std::size_t>(it - nodes.begin()) - 1;
  return {i, (x - nodes[i]) / (nodes[i + 1] - nodes[i])};
}

// ∫_a^b f(γ) sinγ dγ for f linear from fa at a to fb at b (radians), exactly.
double linear_times_sin_integral(double a, double b, double fa, double fb) {
  const double h = b - a;
  // ∫(γ−a) sinγ dγ over [a,b] = sin b − sin a − h cos b.
  const double moment = std::sin(b) - std::sin(a) - h * std::cos(b);
  return fa * (std::cos(a) - std::cos(b)) + (fb - fa) / h * moment;
}

}  // namespace

IntensityDistribution::IntensityDistribution(PhotometricData data) : data_(std::move(data)) {
  validate(data_);
  const std::size_t nc = data_.c_deg.size();
  const std::size_t ng = data_.gamma_deg.size();
  max_candela_ = *std::max_element(data_.candela.begin(), data_.candela.end());

  // The bilinear interpolant is linear in C between planes, so its mean over C at fixed γ is the
  // trapezoidal mean of the planes (periodic: the gap from the last plane back to the first + 360
  // counts too). That mean is piecewise linear in γ and is integrated against sinγ exactly.
  std::vector<double> plane_weight(nc, 1.0);
  if (nc > 1) {
    std::fill(plane_weight.begin(), plane_weight.end(), 0.0);
    for (std::size_t i = 0; i < nc; ++i) {
      const std::size_t j = (i + 1) % nc;
      const double width = j == 0 ? data_.c_deg.front() + 360.0 - data_.c_deg.back()
                                  : data_.c_deg[j] - data_.c_deg[i];
      plane_weight[i] += 0.5 * width / 360.0;
      plane_weight[j] += 0.5 * width / 360.0;
    }
  }
  std::vector<double> mean_over_c(ng, 0.0);
  for (std::size_t ic = 0; ic < nc; ++ic) {
    for (std::size_t ig = 0; ig < ng; ++ig) mean_over_c[ig] += plane_weight[ic] * data_.at(ic, ig);
  }
  double integral = 0.0;
  for (std::size_t ig = 0; ig + 1 < ng; ++ig) {
    integral += linear_times_sin_integral(data_.gamma_deg[ig] * kDegToRad,
                                          data_.gamma_deg[ig + 1] * kDegToRad, mean_over_c[ig],
                                          mean_over_c[ig + 1]);
  }
  total_flux_lm_ = 2.0 * std::numbers::pi * integral;
}

double IntensityDistribution::candela(double c_deg, double gamma_deg) const {
  if (data_.candela.empty()) return 0.0;
  const double gamma = std::clamp(gamma_deg, 0.0, 180.0);
  if (gamma < data_.gamma_deg.front() || gamma > data_.gamma_deg.back()) return 0.0;
  const Bracket g = bracket(data_.gamma_deg, gamma);
  const auto plane_value = [&](std::size_t ic) {
    return (1.0 - g.t) * data_.at(ic, g.i) + g.t * data_.at(ic, g.i + 1);
  };
  const std::size_t nc = data_.c_deg.size();
  if (nc == 1) return plane_value(0);

  // Wrap C into [c_first, c_first + 360); past the last plane, interpolate back to the first.
  const double c_first = data_.c_deg.front();
  double c = std::fmod(c_deg - c_first, 360.0);
  if (c < 0.0) c += 360.0;
  c += c_first;
  if (c >= data_.c_deg.back()) {
    const double gap = c_first + 360.0 - data_.c_deg.back();
    const double t = gap > 0.0 ? (c - data_.c_deg.back()) / gap : 0.0;
    return (1.0 - t) * plane_value(nc - 1) + t * plane_value(0);
  }
  const Bracket b = bracket(data_.c_deg, c);
  return (1.0 - b.t) * plane_value(b.i) + b.t * plane_value(b.i + 1);
}

IntensityDistribution IntensityDistribution::from_parts(PhotometricData data, double total_flux_lm,
                                                        double max_candela) {
  validate(data);
  IntensityDistribution out;
  out.data_ = std::move(data);
  out.total_flux_lm_ = total_flux_lm;
  out.max_candela_ = max_candela;
  return out;
}

IntensityDistribution IntensityDistribution::scaled(double factor) const {
  if (!(factor >= 0.0) || !std::isfinite(factor)) {
    throw std::invalid_argument("IntensityDistribution::scaled: factor must be finite and >= 0");
  }
  IntensityDistribution out = *this;
  for (double& v : out.data_.candela) v *= factor;
  // The rescaled table describes a luminaire of that much flux, so its declaration follows.
  if (out.data_.declared_lumens > 0.0) out.data_.declared_lumens *= factor;
  out.total_flux_lm_ *= factor;
  out.max_candela_ *= factor;
  return out;
}

PhotometricData isotropic_photometry(double candela) {
  PhotometricData d;
  d.c_deg = {0.0};
  d.gamma_deg = {0.0, 180.0};
  d.candela = {candela, candela};
  d.declared_lumens = 4.0 * std::numbers::pi * candela;
  d.description = "isotropic";
  return d;
}

PhotometricData lambertian_photometry(double peak_candela) {
  // 0.5° steps: linear interpolation of cos γ then loses about h²/12 ≈ 6e-6 of the flux π·I0.
  constexpr int kSteps = 180;
  PhotometricData d;
  d.c_deg = {0.0};
  for (int i = 0; i <= kSteps; ++i) {
    const double gamma = 90.0 * i / kSteps;
    d.gamma_deg.push_back(gamma);
    d.candela.push_back(i == kSteps ? 0.0 : peak_candela * std::cos(gamma * kDegToRad));
  }
  d.declared_lumens = std::numbers::pi * peak_candela;
  d.description = "lambertian";
  return d;
}

}  // namespace imrad
