// Analytical small-strain stiffness of the paper's packings ("Yimsiri & Soga 2000 as adopted":
// homogeneous contact forces, k_N from the rough law at the contact force, k_T = 2(1-nu)/(2-nu)
// k_N, Eq. 15). Derivations: docs/wave_analytic.md. Pure functions over the rough law; SI units.
#ifndef LIGGGHTS_ROUGH_WAVE_ANALYTIC_H
#define LIGGGHTS_ROUGH_WAVE_ANALYTIC_H

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "packing/fcc_prestress.h"
#include "material.h"
#include "rough_law.h"

namespace wave {

// Spheres and walls of one material (contact_models/material.h): built from a study file or a
// manifest.
using Material = rough::Material;

struct ContactStiffness {
  double N = 0, delta = 0, k_N = 0, k_T = 0;
};

// Tangent k_N of the rough law at force N (Eqs. 5-7 differentiated), k_T from Eq. 15.
inline ContactStiffness contact_at(const Material &m, const rough::Stages &s, double R_star,
                                   double N) {
  ContactStiffness c;
  c.N = N;
  c.delta = rough::overlap_at(s, m.E_star(), R_star, N);
  c.k_N = rough::normal_contact(s, m.E_star(), R_star, c.delta).k_N;
  c.k_T = m.k_T_ratio() * c.k_N;
  return c;
}

// The FCC lattice of the paper ([001] along z), linearised about its pre-stressed state: the
// per-sphere stiffnesses of the layer chain (docs/wave_analytic.md, "FCC layer chain") for the
// S-wave polarised along `polarisation` (x or y; the P-wave's K_z does not depend on it). Under
// anisotropic stress (docs/anisotropic_stress.md) the polarisation picks the inter-layer normal's
// component a = d_p / (2 d_out) and the in-layer rows along p, whose k_T resists the rotation.
struct FccChain {
  packing::FccState geometry;
  double m = 0, I = 0, r = 0;  // sphere mass, moment of inertia, contact arm (R)
  double a = 0, c = 0;         // inter-layer contact normal: a along the polarisation, c along z
  double K_x = 0, K_z = 0;  // inter-layer translational stiffness per sphere, x and z motion [N/m]
  double k_T_out = 0;       // one inter-layer contact's k_T [N/m]
  double k_T_in = 0;        // k_T of one in-layer contact of the rows along the polarisation [N/m]
  double k_T_wall = 0, k_N_wall = 0;
  double area = 0;  // sample area per sphere of a layer, d_x d_y [m^2]
  int layers = 0;
};

inline FccChain fcc_chain(const Material &m, double sigma, int layers_z, int layers_xy = 4,
                          const packing::StressRatios &ratios = {}, char polarisation = 'x') {
  if (polarisation != 'x' && polarisation != 'y')
    throw std::invalid_argument("fcc_chain: the polarisation must be x or y");
  m.check();
  packing::FccInput in;
  in.D = m.D;
  in.E_star_pp = in.E_star_pw = m.E_star();
  in.pp = m.stages_pair();
  in.pw = m.stages_wall();
  in.sigma = sigma;
  in.ratios = ratios;
  in.layers_z = layers_z;
  in.layers_xy = layers_xy;
  FccChain k;
  k.geometry = packing::fcc_prestress(in);
  const packing::FccState &g = k.geometry;
  k.layers = layers_z;
  k.m = m.mass();
  k.I = m.inertia();
  k.r = m.R();
  const bool along_x = polarisation == 'x';
  k.a = (along_x ? g.d_x : g.d_y) / (2.0 * g.d_out);
  k.c = g.h / g.d_out;
  const rough::Stages pair = m.stages_pair(), wall_law = m.stages_wall();
  const ContactStiffness out = contact_at(m, pair, m.R_star_pair(), g.N_out),
                         in_layer = contact_at(m, pair, m.R_star_pair(), along_x ? g.N_x : g.N_y),
                         wall = contact_at(m, wall_law, m.R_star_wall(), g.N_wall);
  k.k_T_out = out.k_T;
  k.k_T_in = in_layer.k_T;
  k.k_T_wall = wall.k_T;
  k.k_N_wall = wall.k_N;
  // 4 contacts to the next layer; the pre-stress N_out turns with the contact normal (geometric
  // stiffness N/d per unit transverse relative displacement).
  const double geo = g.N_out / g.d_out;
  k.K_x = 4.0 * (out.k_N * k.a * k.a + (out.k_T + geo) * (1.0 - k.a * k.a));
  k.K_z = 4.0 * (out.k_N * k.c * k.c + (out.k_T + geo) * (1.0 - k.c * k.c));
  k.area = g.d_x * g.d_y;
  return k;
}

// Long-wave (static) shear modulus along [001] with the rotations in moment equilibrium, and the
// wave velocities; rho_bulk = m / (d_x d_y h).
struct LongWave {
  double G = 0, M = 0, rho = 0, V_S = 0, V_P = 0, theta_per_gamma = 0;
};

inline LongWave fcc_long_wave(const FccChain &k) {
  LongWave w;
  const double h = k.geometry.h;
  // uniform shear gamma: moment balance of a sphere, 2 x 4 inter-layer + 2 in-layer contacts
  w.theta_per_gamma =
      2.0 * k.k_T_out * k.c * h / (k.r * (4.0 * k.k_T_out * (k.a * k.a + k.c * k.c) + k.k_T_in));
  const double F_per_gamma = k.K_x * h - 8.0 * k.k_T_out * k.r * k.c * w.theta_per_gamma;
  w.G = F_per_gamma / k.area;
  w.M = k.K_z * h / k.area;
  w.rho = k.m / (k.area * h);
  w.V_S = std::sqrt(w.G / w.rho);
  w.V_P = std::sqrt(w.M / w.rho);
  return w;
}

// Dispersion of the layer chain (docs/wave_analytic.md, "Dispersion"): for a plane wave
// u_n = U exp(i(q n h - omega t)) the S-wave chain (translation and rotation per layer) has
//   (A - m w^2)(C - I w^2) = B^2,  A = 4 K_x sin^2(qh/2),  B = 8 k_T r c sin(qh),
//   C = 16 r^2 k_T (a^2 + c^2) cos^2(qh/2) + 4 k_T,in r^2,
// whose lower root is the acoustic branch; the P-wave chain m w^2 = 4 K_z sin^2(qh/2). At the
// frequency f: the wavenumber q of the acoustic branch, the phase velocity w/q and the group velocity
// dw/dq; NaN above the branch's highest frequency (the zone edge q = pi/h: no travelling wave).
struct Dispersion {
  double q = NAN, phase = NAN, group = NAN, f_max = NAN;
};

inline double fcc_branch_omega(const FccChain &k, bool shear, double q) {
  const double h = k.geometry.h, s = std::sin(0.5 * q * h), c2 = 1.0 - s * s;
  if (!shear) return 2.0 * std::sqrt(k.K_z / k.m) * s;
  const double A = 4.0 * k.K_x * s * s, B = 8.0 * k.k_T_out * k.r * k.c * std::sin(q * h);
  const double C = 16.0 * k.r * k.r * k.k_T_out * (k.a * k.a + k.c * k.c) * c2 +
                   4.0 * k.k_T_in * k.r * k.r;
  // m I X^2 - (m C + I A) X + (A C - B^2) = 0 with X = w^2; the acoustic branch is the lower root,
  // written as 2 (AC - B^2) / (p + sqrt(p^2 - 4 m I (AC - B^2))) to keep its digits at small q
  const double p = k.m * C + k.I * A, det = A * C - B * B;
  const double X = 2.0 * det / (p + std::sqrt(std::max(0.0, p * p - 4.0 * k.m * k.I * det)));
  return std::sqrt(std::max(0.0, X));
}

inline Dispersion fcc_dispersion(const FccChain &k, bool shear, double f) {
  Dispersion d;
  const double h = k.geometry.h, q_edge = M_PI / h, w = 2.0 * M_PI * f;
  d.f_max = fcc_branch_omega(k, shear, q_edge) / (2.0 * M_PI);
  if (!(f > 0) || !(f < d.f_max)) return d;
  double lo = 0.0, hi = q_edge;  // the acoustic branch rises monotonically to the zone edge
  for (int i = 0; i < 200 && hi - lo > 1e-15 * q_edge; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fcc_branch_omega(k, shear, mid) < w ? lo : hi) = mid;
  }
  d.q = 0.5 * (lo + hi);
  d.phase = w / d.q;
  const double dq = 1e-6 * q_edge;
  d.group = (fcc_branch_omega(k, shear, std::min(q_edge, d.q + dq)) -
             fcc_branch_omega(k, shear, std::max(0.0, d.q - dq))) /
            (std::min(q_edge, d.q + dq) - std::max(0.0, d.q - dq));
  return d;
}

// Random isotropic packing with homogeneous contact forces (Yimsiri & Soga 2000;
// docs/wave_analytic.md): mean contact force N = pi D^2 sigma' / (C_N phi), G = C_N phi (2 k_N + 3
// k_T) / (10 pi D), K = C_N phi k_N / (3 pi D), phi = 1 / (1 + e), bulk density rho_p phi.
struct RandomAnalytic {
  double N = 0, k_N = 0, k_T = 0, G = 0, K = 0, rho = 0, V_S = 0, V_P = 0;
};

inline RandomAnalytic random_isotropic(const Material &m, double sigma, double void_ratio,
                                       double C_N) {
  m.check();
  if (!(sigma > 0) || !(void_ratio > 0) || !(C_N > 0))
    throw std::invalid_argument("random_isotropic: need sigma' > 0, e > 0 and C_N > 0");
  RandomAnalytic r;
  const double phi = 1.0 / (1.0 + void_ratio);
  r.N = M_PI * m.D * m.D * sigma / (C_N * phi);
  const ContactStiffness c = contact_at(m, m.stages_pair(), m.R_star_pair(), r.N);
  r.k_N = c.k_N;
  r.k_T = c.k_T;
  r.G = C_N * phi * (2.0 * c.k_N + 3.0 * c.k_T) / (10.0 * M_PI * m.D);
  r.K = C_N * phi * c.k_N / (3.0 * M_PI * m.D);
  r.rho = m.rho_p * phi;
  r.V_S = std::sqrt(r.G / r.rho);
  r.V_P = std::sqrt((r.K + 4.0 * r.G / 3.0) / r.rho);
  return r;
}

// Bulk density of a sample from its void ratio (G0 = rho_d V_S^2).
inline double bulk_density(double rho_p, double void_ratio) {
  return rho_p / (1.0 + void_ratio);
}

}  // namespace wave

#endif
