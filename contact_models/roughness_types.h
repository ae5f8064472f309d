// A distribution of surface roughness over the spheres, realised as atom types of one roughness each
// (the LIGGGHTS models read surfaceRoughness per type): S_q of a sphere is log-normal with the study's
// mean and coefficient of variation, and the types are its n equal-probability bins, each represented
// by the RMS roughness of its bin. Derivation and the accuracy rule: docs/roughness_distribution.md.
// Pure, no LIGGGHTS dependency; SI units.
#ifndef LIGGGHTS_ROUGH_ROUGHNESS_TYPES_H
#define LIGGGHTS_ROUGH_ROUGHNESS_TYPES_H

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/math/special_functions/erf.hpp>

namespace rough {

// The most types a study may ask for: LIGGGHTS keeps (types + 1)^2 friction coefficients per stage.
constexpr int max_roughness_types = 64;

struct RoughnessTypes {
  std::vector<double> S_q;  // roughness of each type [m], rising; one per equal share of the spheres
  double mean = 0.0;        // mean of the types' S_q [m]
  double sd = 0.0;          // their standard deviation [m]
};

namespace detail {
// Standard normal distribution function and its inverse.
inline double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }
inline double normal_quantile(double p) {
  return -std::sqrt(2.0) * boost::math::erfc_inv(2.0 * p);
}
}  // namespace detail

// The n equal-probability bins of a log-normal S_q with mean `mean` and coefficient of variation cv,
// each represented by its RMS roughness sqrt(E[S^2 | bin]). With ln S ~ N(m, s^2), s^2 = ln(1 + cv^2),
// m = ln(mean) - s^2/2, the bin between the quantiles z_k and z_k+1 of ln S has
//   E[S^2 ; bin] = exp(2m + 2s^2) [Phi(z_k+1 - 2s) - Phi(z_k - 2s)].
// So the types' mean square equals the distribution's, E[S^2] = mean^2 (1 + cv^2), and so does the
// mean of S_q*^2 = S_q,i^2 + S_q,j^2 over all pairs of spheres, the quantity the law's stages scale with
// (below Eq. 4).
inline RoughnessTypes lognormal_bins(double mean, double cv, int n) {
  RoughnessTypes t;
  if (n < 1) throw std::invalid_argument("lognormal_bins: at least one type");
  if (cv == 0.0 || mean == 0.0) {
    t.S_q.assign(1, mean);
    t.mean = mean;
    return t;
  }
  const double s2 = std::log1p(cv * cv), s = std::sqrt(s2), m = std::log(mean) - 0.5 * s2;
  const double second_moment = std::exp(2.0 * m + 2.0 * s2);
  double lower = 0.0;  // Phi(z_k - 2s); z_0 = -infinity
  for (int k = 1; k <= n; ++k) {
    const double upper = k == n ? 1.0 : detail::normal_cdf(detail::normal_quantile(double(k) / n) - 2.0 * s);
    t.S_q.push_back(std::sqrt(n * second_moment * (upper - lower)));
    lower = upper;
  }
  double sum = 0.0, sum2 = 0.0;
  for (double v : t.S_q) sum += v, sum2 += v * v;
  t.mean = sum / n;
  t.sd = std::sqrt(std::fmax(0.0, sum2 / n - t.mean * t.mean));
  return t;
}

// The fewest types whose mean and standard deviation are each within `accuracy` times the mean of
// the distribution's (both are roughnesses, measured against the roughness of the study row); cv = 0
// (or a smooth mean) is one type of exactly the mean, and a spread below the accuracy one type.
inline RoughnessTypes lognormal_types(double mean, double cv, double accuracy) {
  if (!(mean >= 0.0) || !(cv >= 0.0) || !(accuracy > 0.0))
    throw std::invalid_argument("lognormal_types: mean >= 0, cv >= 0 and accuracy > 0 are required");
  if (cv == 0.0 || mean == 0.0) return lognormal_bins(mean, cv, 1);
  for (int n = 1; n <= max_roughness_types; ++n) {
    const RoughnessTypes t = lognormal_bins(mean, cv, n);
    if (std::fabs(t.mean - mean) <= accuracy * mean && std::fabs(t.sd - cv * mean) <= accuracy * mean)
      return t;
  }
  throw std::invalid_argument("a log-normal roughness of cv " + std::to_string(cv) +
                              " needs more than " + std::to_string(max_roughness_types) +
                              " types for an accuracy of " + std::to_string(accuracy));
}

}  // namespace rough

#endif
