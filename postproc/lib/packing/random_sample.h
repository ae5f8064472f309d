// The size of a random sample in sphere diameters D: n spheres in a box L long and W x W periodic
// across, at the solid fraction a random packing of the paper's spheres takes (0.62: its void ratios
// 0.57-0.64 are solid fractions 0.61-0.64). The one place of that fraction: the planner's servo
// chunk (relaxation over a shear-wave transit of L) and the benchmarks' sample sizes use it.
#ifndef LIGGGHTS_ROUGH_RANDOM_SAMPLE_H
#define LIGGGHTS_ROUGH_RANDOM_SAMPLE_H

#include <cmath>

namespace packing {

constexpr double nominal_solid_fraction = 0.62;

// L/D of n spheres at aspect ratio L/W: n (pi/6) = 0.62 W^2 L.
inline double sample_length_of(double n, double aspect) {
  return std::cbrt(aspect * aspect * n * M_PI / 6 / nominal_solid_fraction);
}

// The spheres of a sample L x W x W (in D), to the nearest sphere.
inline long spheres_of(double length, double width) {
  return std::lround(nominal_solid_fraction * width * width * length / (M_PI / 6));
}

}  // namespace packing

#endif
