// The roughness types of a log-normal S_q (contact_models/roughness_types.h) against a second method:
// the bins' quantiles and RMS roughness by numerical integration of the log-normal density.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "roughness_types.h"

namespace {

// The density of ln S ~ N(m, s^2), integrated by Simpson's rule in u = ln S (a second method: no
// error function and no closed form of the partial moments).
struct Quadrature {
  double m, s;
  Quadrature(double mean, double cv) {
    const double s2 = std::log(1.0 + cv * cv);
    s = std::sqrt(s2);
    m = std::log(mean) - 0.5 * s2;
  }
  // integral of S^k over ln S in [u0, u1]
  double moment(int k, double u0, double u1) const {
    const int steps = 20000;
    const double h = (u1 - u0) / steps;
    double sum = 0.0;
    for (int i = 0; i <= steps; ++i) {
      const double u = u0 + i * h, z = (u - m) / s;
      const double f = std::exp(k * u - 0.5 * z * z) / (s * std::sqrt(2.0 * M_PI));
      sum += f * (i == 0 || i == steps ? 1.0 : (i % 2 ? 4.0 : 2.0));
    }
    return sum * h / 3.0;
  }
  // the p-quantile of ln S, by bisection on the integrated density
  double quantile(double p) const {
    double lo = m - 12 * s, hi = m + 12 * s;
    for (int i = 0; i < 80; ++i) {
      const double mid = 0.5 * (lo + hi);
      (moment(0, m - 12 * s, mid) < p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
};

TEST(RoughnessTypes, ZeroSpreadIsOneTypeOfTheMean) {
  const rough::RoughnessTypes t = rough::lognormal_types(1e-6, 0.0, 0.01);
  ASSERT_EQ(t.S_q.size(), 1u);
  EXPECT_EQ(t.S_q[0], 1e-6);  // exactly: the single-value study
  const rough::RoughnessTypes smooth = rough::lognormal_types(0.0, 0.3, 0.01);
  ASSERT_EQ(smooth.S_q.size(), 1u);
  EXPECT_EQ(smooth.S_q[0], 0.0);
}

TEST(RoughnessTypes, BinsAgainstQuadrature) {
  const double mean = 1e-6, cv = 0.3;
  const int n = 8;
  const rough::RoughnessTypes t = rough::lognormal_bins(mean, cv, n);
  ASSERT_EQ(t.S_q.size(), std::size_t(n));
  const Quadrature q(mean, cv);
  double u0 = q.m - 12 * q.s;
  for (int k = 0; k < n; ++k) {
    const double u1 = k + 1 == n ? q.m + 12 * q.s : q.quantile(double(k + 1) / n);
    const double rms = std::sqrt(n * q.moment(2, u0, u1));
    EXPECT_NEAR(t.S_q[k] / rms, 1.0, 1e-7) << "type " << k + 1;
    if (k > 0) {
      EXPECT_GT(t.S_q[k], t.S_q[k - 1]);
    }
    u0 = u1;
  }
}

TEST(RoughnessTypes, MeanSquareIsTheDistributions) {
  for (double cv : {0.1, 0.3, 1.0})
    for (int n : {2, 5, 17}) {
      const rough::RoughnessTypes t = rough::lognormal_bins(2e-7, cv, n);
      double sum2 = 0.0;
      for (double v : t.S_q) sum2 += v * v;
      EXPECT_NEAR(sum2 / n / (4e-14 * (1.0 + cv * cv)), 1.0, 1e-12) << "cv " << cv << ", n " << n;
    }
}

TEST(RoughnessTypes, FewestTypesForTheAccuracy) {
  for (double accuracy : {0.05, 0.02, 0.01}) {
    const double mean = 1e-6, cv = 0.3;
    const rough::RoughnessTypes t = rough::lognormal_types(mean, cv, accuracy);
    const int n = static_cast<int>(t.S_q.size());
    EXPECT_LE(std::fabs(t.mean - mean), accuracy * mean);
    EXPECT_LE(std::fabs(t.sd - cv * mean), accuracy * mean);
    ASSERT_GT(n, 1);
    const rough::RoughnessTypes fewer = rough::lognormal_bins(mean, cv, n - 1);
    EXPECT_TRUE(std::fabs(fewer.mean - mean) > accuracy * mean ||
                std::fabs(fewer.sd - cv * mean) > accuracy * mean)
        << n - 1 << " types would do for " << accuracy;
  }
  // a spread below the accuracy is one type; one finer than 64 types can give is refused
  EXPECT_EQ(rough::lognormal_types(1e-6, 0.005, 0.01).S_q.size(), 1u);
  EXPECT_THROW(rough::lognormal_types(1e-6, 1.0, 1e-3), std::invalid_argument);
}

}  // namespace
