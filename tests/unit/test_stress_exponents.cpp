// The stress exponents of V_S (wave/stress_exponents.h) recovered from synthetic velocities of a
// known power law, V = C sigma_z^a sigma_p^b sigma_o^c: exactly with two ratio pairs, and as n and
// b - c only with one (the identifiability stated in docs/anisotropic_stress.md).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "packing/stress_state.h"
#include "wave/stress_exponents.h"

namespace {

constexpr double C = 9.0, a = 0.13, b = 0.11, c = 0.02;

// S-waves polarised in x and in y through the states of each mean stress and ratio pair
std::vector<wave::ShearWave> waves(const std::vector<packing::StressRatios> &pairs) {
  std::vector<wave::ShearWave> w;
  for (const auto &k : pairs)
    for (double p : {1e5, 4e5, 1e6}) {
      const auto s = packing::principal_stresses(p, k);
      for (int pol = 0; pol < 2; ++pol) {
        const double sp = s[pol], so = s[1 - pol];
        w.push_back({s[2], sp, so, C * std::pow(s[2], a) * std::pow(sp, b) * std::pow(so, c)});
      }
    }
  return w;
}

TEST(StressExponents, TwoRatioPairsSeparateEveryExponent) {
  const wave::StressExponents e = wave::fit_stress_exponents(waves({{1, 1}, {0.5, 1}}));
  ASSERT_TRUE(e.full);
  EXPECT_NEAR(e.a, a, 1e-10);
  EXPECT_NEAR(e.b, b, 1e-10);
  EXPECT_NEAR(e.c, c, 1e-10);
  EXPECT_LT(e.rms, 1e-12);
}

TEST(StressExponents, OneRatioPairGivesTheSumAndTheDifference) {
  const wave::StressExponents e = wave::fit_stress_exponents(waves({{0.5, 0.8}}));
  EXPECT_FALSE(e.full);
  ASSERT_TRUE(e.has_b_minus_c);
  EXPECT_NEAR(e.n, a + b + c, 1e-10);
  EXPECT_NEAR(e.b_minus_c, b - c, 1e-10);
  EXPECT_TRUE(std::isnan(e.a));
}

TEST(StressExponents, IsotropicStatesGiveTheSumOnly) {
  const wave::StressExponents e = wave::fit_stress_exponents(waves({{1, 1}}));
  EXPECT_FALSE(e.has_b_minus_c);
  EXPECT_NEAR(e.n, a + b + c, 1e-10);
}

TEST(StressExponents, RefusesNonPositiveValues) {
  EXPECT_THROW(wave::fit_stress_exponents({{1e5, 1e5, 1e5, 0.0}}), std::invalid_argument);
}

}  // namespace
