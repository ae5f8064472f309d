// The principal effective stresses of a study state: stress.mean is the mean stress
// p' = (sigma_x + sigma_y + sigma_z) / 3 (the trace over three, as for the paper's isotropic states)
// and stress.ratios = [sigma_x / sigma_z, sigma_y / sigma_z] its shape (K0 = 0.5: [0.5, 0.5]), so
//   sigma_z = 3 p' / (1 + k_x + k_y),  sigma_x = k_x sigma_z,  sigma_y = k_y sigma_z
// (docs/anisotropic_stress.md). The isotropic state [1, 1] gives sigma_i = p' exactly.
#ifndef LIGGGHTS_ROUGH_STRESS_STATE_H
#define LIGGGHTS_ROUGH_STRESS_STATE_H

#include <array>

namespace packing {

struct StressRatios {
  double x = 1.0, y = 1.0;  // sigma_x / sigma_z, sigma_y / sigma_z
  bool isotropic() const { return x == 1.0 && y == 1.0; }
};

// {sigma_x, sigma_y, sigma_z} [Pa] of the mean stress p' [Pa]
inline std::array<double, 3> principal_stresses(double mean, const StressRatios &k) {
  if (k.isotropic()) return {mean, mean, mean};  // to the last digit
  const double z = 3.0 * mean / (1.0 + k.x + k.y);
  return {k.x * z, k.y * z, z};
}

}  // namespace packing

#endif
