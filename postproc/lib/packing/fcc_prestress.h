// Geometry of the paper's FCC sample ([001] along z, 4 x 4 spheres per (001) layer, periodic in x
// and y, flat walls at the bottom and top) built directly at the contact overlaps that carry the
// principal stresses sigma_x, sigma_y, sigma_z (isotropic: all sigma'). Derivation:
// docs/fcc_prestress.md (anisotropic: docs/anisotropic_stress.md). Pure function over the rough law.
#ifndef LIGGGHTS_ROUGH_FCC_PRESTRESS_H
#define LIGGGHTS_ROUGH_FCC_PRESTRESS_H

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "packing/stress_state.h"
#include "rough_law.h"

namespace packing {

struct FccInput {
  double D = 0.0;          // sphere diameter [m] (the material's)
  double E_star_pp = 0.0;  // E* sphere-sphere [Pa]
  double E_star_pw = 0.0;  // E* sphere-wall [Pa]
  rough::Stages pp, pw;    // law stages sphere-sphere and sphere-wall
  double sigma = 0.0;      // target mean stress p' [Pa]
  StressRatios ratios;     // sigma_x / sigma_z, sigma_y / sigma_z (isotropic: 1, 1)
  int layers_xy = 4;       // spheres per row in x and y
  int layers_z = 200;      // (001) layers
};

struct FccState {
  std::array<double, 3> sigma{};  // the principal stresses carried [Pa]
  double d_x = 0.0, d_y = 0.0;    // in-layer centre distances of the x and the y rows [m]
  double d_out = 0.0;  // centre distance to the 4 neighbours in each adjacent layer [m]
  double h = 0.0;      // layer spacing [m]
  double delta_x = 0.0, delta_y = 0.0, delta_out = 0.0, delta_wall = 0.0;  // overlaps [m]
  double N_x = 0.0, N_y = 0.0, N_out = 0.0, N_wall = 0.0;  // contact forces [N]
  double z_first = 0.0;  // centre of the first layer above the bottom wall (z = 0) [m]
  double H = 0.0;        // wall separation [m]
  double L_x = 0.0, L_y = 0.0;  // periodic box sides [m]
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
  s.sigma = principal_stresses(in.sigma, in.ratios);
  const double sx = s.sigma[0], sy = s.sigma[1], sz = s.sigma[2];
  s.d_x = s.d_y = s.d_out = in.D;
  const auto spacing = [&] {
    return std::sqrt(s.d_out * s.d_out - 0.25 * (s.d_x * s.d_x + s.d_y * s.d_y));
  };
  for (s.iterations = 1; s.iterations <= 100; ++s.iterations) {
    s.h = spacing();
    // z balance of a layer: 4 contacts to the layer above carry sigma_z on the area d_x d_y of a
    // sphere.
    s.N_out = sz * s.d_x * s.d_y * s.d_out / (4.0 * s.h);
    s.N_wall = sz * s.d_x * s.d_y;
    s.delta_wall = rough::overlap_at(in.pw, in.E_star_pw, R, s.N_wall);
    s.H = (L - 1.0) * s.h + 2.0 * (R - s.delta_wall);
    // x (y) balance: sigma_xx (sigma_yy) of the Love-Weber average over the volume between the
    // walls equals sigma_x (sigma_y).
    s.N_x = (sx * s.d_y * s.H - (L - 1.0) * s.N_out * s.d_x / s.d_out) / L;
    s.N_y = (sy * s.d_x * s.H - (L - 1.0) * s.N_out * s.d_y / s.d_out) / L;
    if (!(s.N_x > 0.0) || !(s.N_y > 0.0))
      throw std::invalid_argument(
          std::string("fcc: no positive in-layer force of the ") + (s.N_x > 0.0 ? "y" : "x") +
          " rows carries sigma_" + (s.N_x > 0.0 ? "y" : "x") +
          " (the inter-layer contacts alone give about sigma_z / 2 laterally: a ratio below ~0.5, "
          "or too few layers)");
    s.delta_x = rough::overlap_at(in.pp, in.E_star_pp, R_pp, s.N_x);
    s.delta_y = rough::overlap_at(in.pp, in.E_star_pp, R_pp, s.N_y);
    s.delta_out = rough::overlap_at(in.pp, in.E_star_pp, R_pp, s.N_out);
    const double d_x = in.D - s.delta_x, d_y = in.D - s.delta_y, d_out = in.D - s.delta_out;
    const bool done = std::fabs(d_x - s.d_x) < 1e-15 * in.D &&
                      std::fabs(d_y - s.d_y) < 1e-15 * in.D &&
                      std::fabs(d_out - s.d_out) < 1e-15 * in.D;
    s.d_x = d_x;
    s.d_y = d_y;
    s.d_out = d_out;
    if (done) break;
  }
  s.h = spacing();
  s.z_first = R - s.delta_wall;
  s.H = (L - 1.0) * s.h + 2.0 * s.z_first;
  s.L_x = in.layers_xy * s.d_x;
  s.L_y = in.layers_xy * s.d_y;
  return s;
}

// Love-Weber stress of the construction (compressive positive), for checking the derivation:
// sigma_xx = [L N_x d_x + (L-1) N_out d_x^2 / d_out] / (d_x d_y H), sigma_yy alike, and sigma_zz
// from the walls.
inline double fcc_sigma_xx(const FccInput &in, const FccState &s) {
  const double L = in.layers_z;
  return (L * s.N_x * s.d_x + (L - 1.0) * s.N_out * s.d_x * s.d_x / s.d_out) /
         (s.d_x * s.d_y * s.H);
}
inline double fcc_sigma_yy(const FccInput &in, const FccState &s) {
  const double L = in.layers_z;
  return (L * s.N_y * s.d_y + (L - 1.0) * s.N_out * s.d_y * s.d_y / s.d_out) /
         (s.d_x * s.d_y * s.H);
}
inline double fcc_sigma_zz(const FccState &s) { return s.N_wall / (s.d_x * s.d_y); }

}  // namespace packing

#endif
