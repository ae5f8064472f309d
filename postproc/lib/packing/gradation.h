// A grading curve as a soils laboratory reports it (percent passing by mass at each sieve) realised as
// discrete size classes for LIGGGHTS' `particledistribution/discrete`, whose templates have one radius
// each (`particletemplate/sphere ... radius constant`, the only style of LIGGGHTS 3.8). Read from a
// study file's `particles.gradation` (study/study_file.h; docs/gradation.md).
//   Between sieves the passing is linear in ln d (the semi-log plot of the laboratory), so the mass is
// spread evenly over ln d. Each sieve interval is split into sub-classes of equal ln-width, as many as
// keep each class's mass share at most `accuracy` percent: the realised staircase then lies within
// `accuracy` of the curve everywhere and equals it at every class boundary. A class of mass share w on
// [d1, d2] is one diameter d_c with the class's number of spheres per unit mass:
//   N/M = (6 / (rho pi)) (d1^-3 - d2^-3) / (3 ln(d2/d1)) = 6 / (rho pi d_c^3)
//   =>  d_c = [3 ln(d2/d1) / (d1^-3 - d2^-3)]^(1/3)   (d1 <= d_c <= d2; d_c -> d1 = d2 for a thin class).
#ifndef LIGGGHTS_ROUGH_GRADATION_H
#define LIGGGHTS_ROUGH_GRADATION_H

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace packing {

struct Sieve {
  double d = 0;        // sieve opening [m]
  double passing = 0;  // percent passing by mass [%]
};

struct SizeClass {
  double d_lo = 0, d_hi = 0;  // the class's interval [m]
  double d = 0;               // its one diameter (number-preserving, above) [m]
  double mass_fraction = 0;   // [-], the classes' sum is 1
};

// The curve must rise from 0 % to 100 % over rising sieve sizes (what lies outside is unknown).
inline void check_grading(const std::vector<Sieve> &curve) {
  if (curve.size() < 2) throw std::invalid_argument("a grading curve needs at least two sieves");
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const Sieve &s = curve[i];
    if (!(s.d > 0) || !std::isfinite(s.d))
      throw std::invalid_argument("sieve " + std::to_string(i + 1) + ": the size must be > 0 m");
    if (!(s.passing >= 0 && s.passing <= 100))
      throw std::invalid_argument("sieve " + std::to_string(i + 1) + ": percent passing must lie in [0, 100]");
    if (i > 0 && !(s.d > curve[i - 1].d))
      throw std::invalid_argument("sieve " + std::to_string(i + 1) + ": sizes must rise");
    if (i > 0 && s.passing < curve[i - 1].passing)
      throw std::invalid_argument("sieve " + std::to_string(i + 1) + ": percent passing must not fall");
  }
  if (curve.front().passing != 0)
    throw std::invalid_argument("the smallest sieve must pass 0 % (the curve's lower end)");
  if (curve.back().passing != 100)
    throw std::invalid_argument("the largest sieve must pass 100 % (the curve's upper end)");
}

// Percent passing of the curve at d (semi-log interpolation; 0 below, 100 above).
inline double percent_passing(const std::vector<Sieve> &curve, double d) {
  if (d <= curve.front().d) return 0.0;
  if (d >= curve.back().d) return 100.0;
  std::size_t i = 1;
  while (curve[i].d < d) ++i;
  const Sieve &a = curve[i - 1], &b = curve[i];
  return a.passing + (b.passing - a.passing) * std::log(d / a.d) / std::log(b.d / a.d);
}

inline double number_preserving_diameter(double d1, double d2) {
  if (d2 / d1 - 1 < 1e-6) return std::sqrt(d1 * d2);  // thin: the limit, without cancellation
  return std::cbrt(3.0 * std::log(d2 / d1) / (std::pow(d1, -3) - std::pow(d2, -3)));
}

inline std::vector<SizeClass> size_classes(const std::vector<Sieve> &curve, double accuracy) {
  check_grading(curve);
  if (!(accuracy > 0 && accuracy <= 100))
    throw std::invalid_argument("the accuracy must lie in (0, 100] percent passing");
  std::vector<SizeClass> out;
  for (std::size_t i = 1; i < curve.size(); ++i) {
    const Sieve &a = curve[i - 1], &b = curve[i];
    const double share = b.passing - a.passing;
    if (share == 0) continue;  // no mass between these sieves
    const int m = static_cast<int>(std::ceil(share / accuracy - 1e-12));
    const double step = std::log(b.d / a.d) / m;
    for (int k = 0; k < m; ++k) {
      SizeClass c;
      c.d_lo = a.d * std::exp(k * step);
      c.d_hi = k + 1 == m ? b.d : a.d * std::exp((k + 1) * step);
      c.d = number_preserving_diameter(c.d_lo, c.d_hi);
      c.mass_fraction = share / m / 100.0;
      out.push_back(c);
    }
  }
  return out;
}

// Mean diameters of the classes from their mass fractions w_i (sum 1): the Sauter mean
// d32 = sum n d^3 / sum n d^2 = 1 / sum(w_i / d_i), the diameter of the mean contact force under a
// stress (N ~ sigma' d32^2 per contact, docs/gradation.md), and the volume mean by number
// d_v = (sum n d^3 / sum n)^(1/3) = (1 / sum(w_i / d_i^3))^(1/3), that of the mean sphere volume.
inline double sauter_mean(const std::vector<SizeClass> &classes) {
  double s = 0;
  for (const auto &c : classes) s += c.mass_fraction / c.d;
  return 1.0 / s;
}
inline double volume_mean(const std::vector<SizeClass> &classes) {
  double s = 0;
  for (const auto &c : classes) s += c.mass_fraction / (c.d * c.d * c.d);
  return std::cbrt(1.0 / s);
}

// The largest difference in percent passing between a set of spheres (diameters, equal density) and
// the curve, over the spheres' own sizes and the sieves: the figure a laboratory would quote.
inline double largest_passing_difference(const std::vector<Sieve> &curve,
                                         std::vector<double> diameters) {
  if (diameters.empty()) throw std::invalid_argument("no spheres");
  std::sort(diameters.begin(), diameters.end());
  double total = 0;
  for (double d : diameters) total += d * d * d;
  double worst = 0, below = 0;  // mass strictly below the current size
  for (std::size_t i = 0; i < diameters.size();) {
    const double d = diameters[i];
    double here = 0;
    for (; i < diameters.size() && diameters[i] == d; ++i) here += d * d * d;
    // the realised curve jumps at d: compare both sides of the step
    worst = std::fmax(worst, std::fabs(100 * below / total - percent_passing(curve, d)));
    below += here;
    worst = std::fmax(worst, std::fabs(100 * below / total - percent_passing(curve, d)));
  }
  for (const Sieve &s : curve) {
    double passing = 0;
    for (double d : diameters)
      if (d <= s.d) passing += d * d * d;
    worst = std::fmax(worst, std::fabs(100 * passing / total - s.passing));
  }
  return worst;
}

}  // namespace packing

#endif
