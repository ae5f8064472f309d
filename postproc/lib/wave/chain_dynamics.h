// Equations of motion of the FCC layer chain (docs/wave_analytic.md): every sphere of a (001) layer
// moves alike, so the lattice is a chain of layers with one translation u_n (along x for an S-wave,
// z for a P-wave) and, for the S-wave, one rotation theta_n about y per layer. Linear about the
// pre-stressed state; the bottom wall moves by X(t), the top wall is fixed. A second code for the
// lattice response.
#ifndef LIGGGHTS_ROUGH_WAVE_CHAIN_DYNAMICS_H
#define LIGGGHTS_ROUGH_WAVE_CHAIN_DYNAMICS_H

#include <vector>

#include "wave/analytic.h"

namespace wave {

struct ChainState {
  std::vector<double> u, theta, v, omega;  // per layer [m], [rad], [m/s], [rad/s]
  explicit ChainState(int layers)
      : u(layers, 0.0), theta(layers, 0.0), v(layers, 0.0), omega(layers, 0.0) {}
};

struct ChainLoads {
  std::vector<double> F, M;  // per sphere of each layer [N], [N m]
  double F_bottom_wall =
      0;  // force on each wall from one sphere of the adjacent layer (change from the
  double F_top_wall = 0;  // pre-stress) along the motion [N]
};

// shear = true: x translation and y rotation; false: z translation (P-wave, no rotation by
// symmetry).
inline void chain_loads(const FccChain &k, bool shear, const ChainState &s, double X,
                        ChainLoads &out) {
  const int L = k.layers;
  out.F.assign(L, 0.0);
  out.M.assign(L, 0.0);
  const double r = k.r;
  for (int n = 0; n + 1 < L;
       ++n) {  // the 4 contacts between layer n and n + 1, force on the lower sphere
    const double du = s.u[n + 1] - s.u[n];
    double F, M = 0.0;
    if (shear) {
      const double Theta = s.theta[n] + s.theta[n + 1];
      F = k.K_x * du - 4.0 * k.k_T_out * r * k.c * Theta;
      M = 4.0 * r * k.k_T_out * (k.c * du - r * (k.a * k.a + k.c * k.c) * Theta);
    } else {
      F = k.K_z * du;
    }
    out.F[n] += F;
    out.F[n + 1] -= F;
    out.M[n] += M;  // the same moment on both spheres of a contact
    out.M[n + 1] += M;
  }
  if (shear) {
    for (int n = 0; n < L; ++n)
      out.M[n] -= 4.0 * k.k_T_in * r * r * s.theta[n];    // in-layer x-bonds
    const double d_bottom = X - s.u[0] + r * s.theta[0];  // wall minus sphere surface, tangential
    const double d_top = -s.u[L - 1] - r * s.theta[L - 1];
    out.F[0] += k.k_T_wall * d_bottom;
    out.M[0] -= r * k.k_T_wall * d_bottom;
    out.F[L - 1] += k.k_T_wall * d_top;
    out.M[L - 1] += r * k.k_T_wall * d_top;
    out.F_bottom_wall = -k.k_T_wall * d_bottom;
    out.F_top_wall = -k.k_T_wall * d_top;
  } else {
    const double d_bottom = X - s.u[0], d_top = s.u[L - 1];  // changes of the wall overlaps
    out.F[0] += k.k_N_wall * d_bottom;
    out.F[L - 1] -= k.k_N_wall * d_top;
    out.F_bottom_wall = -k.k_N_wall * d_bottom;
    out.F_top_wall = k.k_N_wall * d_top;
  }
}

}  // namespace wave

#endif
