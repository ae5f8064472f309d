// Geometry of the paper's FCC sample ([001] along z, 4 x 4 spheres per (001) layer, periodic in x
// and y, flat walls at the bottom and top) built directly at the contact overlaps that carry an
// isotropic stress sigma'. Derivation: docs/fcc_prestress.md. Pure function over the rough law.
#ifndef LIGGGHTS_ROUGH_FCC_PRESTRESS_H
#define LIGGGHTS_ROUGH_FCC_PRESTRESS_H

#include <cmath>
#include <stdexcept>
#include <string>

#include "rough_law.h"

namespace packing {

struct FccInput {
  double D = 0.0;          // sphere diameter [m] (the material's)
  double E_star_pp = 0.0;  // E* sphere-sphere [Pa]
  double E_star_pw = 0.0;  // E* sphere-wall [Pa]
  rough::Stages pp, pw;    // law stages sphere-sphere and sphere-wall
  double sigma = 0.0;      // target isotropic stress [Pa]
  int layers_xy = 4;       // spheres per row in x and y
  int layers_z = 200;      // (001) layers
};

struct FccState {
  double d_xy = 0.0;   // in-layer centre distance (x and y rows) [m]
  double d_out = 0.0;  // centre distance to the 4 neighbours in each adjacent layer [m]
  double h = 0.0;      // layer spacing [m]
  double delta_in = 0.0, delta_out = 0.0, delta_wall = 0.0;  // overlaps [m]
  double N_in = 0.0, N_out = 0.0, N_wall = 0.0;              // contact forces [N]
  double z_first = 0.0;  // centre of the first layer above the bottom wall (z = 0) [m]
  double H = 0.0;        // wall separation [m]
  double L_xy = 0.0;     // periodic box side [m]
  int iterations = 0;
};

inline FccState fcc_prestress(const FccInput &in) {
  if (!(in.sigma > 0.0) || !std::isfinite(in.sigma))
    throw std::invalid_argument("fcc: sigma' must be a finite stress > 0 Pa, got " +
                                std::to_string(in.sigma));
  if (in.layers_xy < 2 || in.layers_z < 2)
    throw std::invalid_argument("fcc: need at least 2 spheres per row and 2 layers");
  if (!(in.D > 0.0) || !std::isfinite(in.D))
    throw std::invalid_argument("fcc: the sphere diameter must be > 0 m, got " + std::to_string(in.D));
  const double R = in.D / 2, R_pp = in.D / 4;
  const double L = in.layers_z;
  FccState s;
  s.d_xy = s.d_out = in.D;
  for (s.iterations = 1; s.iterations <= 100; ++s.iterations) {
    s.h = std::sqrt(s.d_out * s.d_out - 0.5 * s.d_xy * s.d_xy);
    // z balance of a layer: 4 contacts to the layer above carry sigma' on the area d_xy^2 of a
    // sphere.
    s.N_out = in.sigma * s.d_xy * s.d_xy * s.d_out / (4.0 * s.h);
    s.N_wall = in.sigma * s.d_xy * s.d_xy;
    s.delta_wall = rough::overlap_at(in.pw, in.E_star_pw, R, s.N_wall);
    s.H = (L - 1.0) * s.h + 2.0 * (R - s.delta_wall);
    // x balance: sigma_xx of the Love-Weber average over the volume between the walls equals
    // sigma'.
    s.N_in = in.sigma * s.d_xy * (s.H - (L - 1.0) * s.d_xy * s.d_xy / (4.0 * s.h)) / L;
    if (!(s.N_in > 0.0))
      throw std::invalid_argument(
          "fcc: no positive in-layer force carries sigma' (too few layers?)");
    s.delta_in = rough::overlap_at(in.pp, in.E_star_pp, R_pp, s.N_in);
    s.delta_out = rough::overlap_at(in.pp, in.E_star_pp, R_pp, s.N_out);
    const double d_xy = in.D - s.delta_in, d_out = in.D - s.delta_out;
    const bool done =
        std::fabs(d_xy - s.d_xy) < 1e-15 * in.D && std::fabs(d_out - s.d_out) < 1e-15 * in.D;
    s.d_xy = d_xy;
    s.d_out = d_out;
    if (done) break;
  }
  s.h = std::sqrt(s.d_out * s.d_out - 0.5 * s.d_xy * s.d_xy);
  s.z_first = R - s.delta_wall;
  s.H = (L - 1.0) * s.h + 2.0 * s.z_first;
  s.L_xy = in.layers_xy * s.d_xy;
  return s;
}

// Love-Weber stress of the construction (compressive positive), for checking the derivation:
// sigma_xx = [L N_in d_xy + (L-1) N_out d_xy^2 / d_out] / (d_xy^2 H) and sigma_zz from the walls.
inline double fcc_sigma_xx(const FccInput &in, const FccState &s) {
  const double L = in.layers_z;
  return (L * s.N_in * s.d_xy + (L - 1.0) * s.N_out * s.d_xy * s.d_xy / s.d_out) /
         (s.d_xy * s.d_xy * s.H);
}
inline double fcc_sigma_zz(const FccState &s) {
  return s.N_wall / (s.d_xy * s.d_xy);
}

}  // namespace packing

#endif
