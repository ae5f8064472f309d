// Size classes of a grading curve (packing/gradation.h) against independent references: the
// number-preserving diameter against quadrature of the number density over ln d, the staircase
// against the curve on a fine grid, and the passing difference of known sets of spheres.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "packing/gradation.h"

namespace {

// A sand as a laboratory reports it: 0.1-2 mm, d50 about 0.5 mm.
const std::vector<packing::Sieve> sand = {
    {0.1e-3, 0}, {0.25e-3, 10}, {0.5e-3, 50}, {1e-3, 85}, {2e-3, 100}};

TEST(Gradation, DiameterKeepsTheNumberOfSpheres) {
  // spheres per unit mass of mass spread evenly over ln d on [d1, d2], by Simpson's rule in ln d
  const double d1 = 0.25e-3, d2 = 0.5e-3;
  const int n = 2000;
  const double h = std::log(d2 / d1) / n;
  double integral = 0;
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    integral += w * std::pow(d1 * std::exp(i * h), -3);
  }
  integral *= h / 3 / std::log(d2 / d1);  // mean of d^-3 over the mass
  const double d = packing::number_preserving_diameter(d1, d2);
  EXPECT_NEAR(std::pow(d, -3) / integral, 1.0, 1e-10);
  EXPECT_GT(d, d1);
  EXPECT_LT(d, std::sqrt(d1 * d2));  // the small spheres dominate the count
  EXPECT_NEAR(packing::number_preserving_diameter(1e-3, 1e-3 * (1 + 1e-9)) / 1e-3, 1.0, 1e-9);
}

TEST(Gradation, StaircaseWithinTheAccuracy) {
  for (double accuracy : {5.0, 2.0, 0.5}) {
    const auto classes = packing::size_classes(sand, accuracy);
    double sum = 0;
    for (const auto &c : classes) {
      EXPECT_LE(100 * c.mass_fraction, accuracy + 1e-12);
      EXPECT_GE(c.d, c.d_lo);
      EXPECT_LE(c.d, c.d_hi);
      sum += c.mass_fraction;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    // the realised curve (all of a class's mass at its diameter) on a fine grid
    double worst = 0;
    for (int i = 0; i <= 4000; ++i) {
      const double d = 0.1e-3 * std::pow(20.0, i / 4000.0);
      double passing = 0;
      for (const auto &c : classes)
        if (c.d <= d) passing += 100 * c.mass_fraction;
      worst = std::fmax(worst, std::fabs(passing - packing::percent_passing(sand, d)));
    }
    EXPECT_LE(worst, accuracy + 1e-9);
    EXPECT_GT(worst, 0.3 * accuracy);  // a staircase: the bound is nearly reached
  }
  EXPECT_EQ(packing::size_classes(sand, 5.0).size(), 2u + 8u + 7u + 3u);
}

TEST(Gradation, PassingDifferenceOfSpheres) {
  // the classes' spheres in the counts their mass shares give (20,000 in the smallest class): within
  // the staircase's accuracy, plus the rounding of the coarsest classes' few spheres
  const auto classes = packing::size_classes(sand, 2.0);
  const packing::SizeClass &first = classes.front();
  std::vector<double> exact;
  for (const auto &c : classes) {
    const long count =
        std::lround(2e4 * c.mass_fraction / first.mass_fraction * std::pow(first.d / c.d, 3));
    for (long k = 0; k < count; ++k) exact.push_back(c.d);
  }
  EXPECT_LT(packing::largest_passing_difference(sand, exact), 2.0 + 0.5);
  // one size only: a grading of 0 to 100 % at 0.5 mm differs by 50 % from this curve there
  EXPECT_NEAR(packing::largest_passing_difference(sand, std::vector<double>(100, 0.5e-3)), 50.0, 1e-9);
}

// The means from mass fractions against the same means counted sphere by sphere.
TEST(Gradation, MeansFromMassFractions) {
  const std::vector<packing::SizeClass> classes = {{1e-3, 1e-3, 1e-3, 0.25}, {2e-3, 2e-3, 2e-3, 0.75}};
  // per unit mass: n_i = w_i / d_i^3 (equal density)
  const double n1 = 0.25 / 1e-9, n2 = 0.75 / 8e-9;
  const double d32 = (n1 * 1e-9 + n2 * 8e-9) / (n1 * 1e-6 + n2 * 4e-6);
  const double dv = std::cbrt((n1 * 1e-9 + n2 * 8e-9) / (n1 + n2));
  EXPECT_NEAR(packing::sauter_mean(classes) / d32, 1.0, 1e-14);
  EXPECT_NEAR(packing::volume_mean(classes) / dv, 1.0, 1e-14);
  EXPECT_NEAR(packing::sauter_mean({{2e-3, 2e-3, 2e-3, 1.0}}), 2e-3, 1e-18);
}

TEST(Gradation, RefusesCurvesThatAreNotCurves) {
  EXPECT_THROW(packing::check_grading({{1e-3, 0}}), std::invalid_argument);
  EXPECT_THROW(packing::check_grading({{1e-3, 0}, {0.5e-3, 100}}), std::invalid_argument);
  EXPECT_THROW(packing::check_grading({{1e-3, 0}, {2e-3, 60}, {3e-3, 50}, {4e-3, 100}}),
               std::invalid_argument);
  EXPECT_THROW(packing::check_grading({{1e-3, 5}, {2e-3, 100}}), std::invalid_argument);
  EXPECT_THROW(packing::check_grading({{1e-3, 0}, {2e-3, 90}}), std::invalid_argument);
  EXPECT_THROW(packing::size_classes(sand, 0.0), std::invalid_argument);
}

}  // namespace
