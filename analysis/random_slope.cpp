#include "analysis/random_slope.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/number_text.hpp"

namespace pdw::analysis {
namespace {

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

}  // namespace

void validate(const RandomSlope& s) {
  if (!std::isfinite(s.mean)) throw std::invalid_argument("random slope: mean " + significant_text(s.mean, 6) + " is not a number");
  if (!(s.sigma > 0 && std::isfinite(s.sigma)))
    throw std::invalid_argument("random slope: sigma is " + significant_text(s.sigma, 6) + ", expected a standard deviation > 0 [rad]");
}

SlopeDraws::SlopeDraws(const RandomSlope& slope, std::uint64_t seed) : slope_(slope), bits_(seed) { validate(slope); }

double SlopeDraws::next() {
  if (has_spare_) {
    has_spare_ = false;
    return slope_.mean + slope_.sigma * spare_;
  }
  // Two uniforms in (0, 1] from 53 bits each, then Box-Muller.
  const auto uniform = [&] { return (static_cast<double>(bits_() >> 11) + 1.0) * 0x1.0p-53; };
  const double r = std::sqrt(-2.0 * std::log(uniform())), phi = 2.0 * std::numbers::pi * uniform();
  spare_ = r * std::sin(phi);
  has_spare_ = true;
  return slope_.mean + slope_.sigma * r * std::cos(phi);
}

std::vector<SlopeBin> discretise(const RandomSlope& slope, int bins, double span) {
  validate(slope);
  if (bins < 1) throw std::invalid_argument("random slope: " + std::to_string(bins) + " bins, expected >= 1");
  if (!(span > 0 && std::isfinite(span)))
    throw std::invalid_argument("random slope: span " + significant_text(span, 6) + " sigma, expected > 0");
  std::vector<SlopeBin> out(static_cast<std::size_t>(bins));
  const double width = 2.0 * span / bins;  // in sigma
  for (int i = 0; i < bins; ++i) {
    const double lo = -span + i * width, hi = lo + width;
    const double p_lo = i == 0 ? 0.0 : normal_cdf(lo), p_hi = i == bins - 1 ? 1.0 : normal_cdf(hi);
    out[static_cast<std::size_t>(i)] = {slope.mean + slope.sigma * 0.5 * (lo + hi), p_hi - p_lo};
  }
  return out;
}

}  // namespace pdw::analysis
