// The one material type of liggghts-rough: uniform spheres of one elastic material and their flat
// walls (the paper's "same material properties and contact models ... for wall boundaries with R =
// infinity"). Every tool builds it from a study file or a manifest (postproc/lib/study/); no value
// of any material is written in code. Pure, no LIGGGHTS dependency; SI units.
#ifndef LIGGGHTS_ROUGH_MATERIAL_H
#define LIGGGHTS_ROUGH_MATERIAL_H

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "rough_law.h"
#include "roughness_types.h"

namespace rough {

struct Material {
  static constexpr double unset = std::numeric_limits<double>::quiet_NaN();
  double G_p = unset;   // particle shear modulus [Pa]            (study key material.shear_modulus)
  double nu_p = unset;  // particle Poisson's ratio [-]            (material.poisson_ratio)
  double rho_p = unset;  // particle density [kg/m^3]               (material.density)
  double D = unset;      // sphere diameter [m]                     (particles.diameter)
  double S_q =
      unset;  // RMS roughness of each sphere surface [m] (one value of particles.roughness)
  double S_q_wall = unset;  // RMS roughness of the walls [m]          (walls.roughness)
  double delta_1_coefficient =
      default_delta_1_coefficient;  // delta_1 / S_q* (paper: 0.82, fit to Eq. 14)
  double delta_2_coefficient = default_delta_2_coefficient;  // delta_2 / S_q* (paper: 1.24)
  // law.model = "rough/cavarretta": the paper's reduction of its law to Cavarretta et al.'s (below
  // Eq. 14: delta_1 = 0, N_T1 = delta_T1 = 0, delta_2 from Eq. 8 or measured); the offset
  // coefficients are then unused.
  bool cavarretta = false;
  double cavarretta_delta_2 = 0.0;  // delta_2 [m]                       (law.cavarretta_delta_2)
  // law.tangential_form: the rough tangential stiffness k_T (Eq. 15 of the tangent k_N) applied to
  // the increments of the tangential displacement (false: `tangential rough`, the paper's) or to
  // the total one (true: stock `tangential history`, F_T = k_T s, so F_T follows k_T when N
  // changes). docs/tangential_form.md.
  bool tangential_total = false;
  // particles.roughness_cv, particles.roughness_accuracy: S_q of a sphere log-normal with mean S_q
  // and this coefficient of variation, realised as atom types (roughness_types.h); 0 = every sphere
  // S_q (the paper's).
  double roughness_cv = 0.0;
  double roughness_accuracy = default_roughness_accuracy;
  static constexpr double default_roughness_accuracy = 0.02;

  // Every value with its allowed range; the message names the study key.
  void check() const {
    const auto need = [](bool ok, const std::string &key, double v, const char *range) {
      if (!ok)
        throw std::invalid_argument(key + " = " + number(v) + " is outside its range " + range);
    };
    need(G_p > 0 && G_p < 1e15, "material.shear_modulus", G_p, "(0, 1e15) Pa");
    need(nu_p > -1 && nu_p < 0.5, "material.poisson_ratio", nu_p, "(-1, 0.5)");
    need(rho_p > 0 && rho_p < 1e6, "material.density", rho_p, "(0, 1e6) kg/m^3");
    need(D > 0 && D < 1e3, "particles.diameter", D, "(0, 1e3) m");
    // S_q above D/10 is no longer a surface roughness of that sphere (and 1e154 would overflow
    // S_q*).
    need(S_q >= 0 && S_q <= 0.1 * D, "particles.roughness", S_q, "[0, D/10] m");
    need(S_q_wall >= 0 && S_q_wall <= 0.1 * D, "walls.roughness", S_q_wall, "[0, D/10] m");
    need(delta_1_coefficient >= 0 && delta_1_coefficient < 1e3, "law.delta_1_coefficient",
         delta_1_coefficient, "[0, 1e3)");
    need(delta_2_coefficient >= 0 && delta_2_coefficient < 1e3, "law.delta_2_coefficient",
         delta_2_coefficient, "[0, 1e3)");
    // delta_2 is an offset of a surface layer, like S_q, so it is bounded like S_q
    need(cavarretta_delta_2 >= 0 && cavarretta_delta_2 <= 0.1 * D, "law.cavarretta_delta_2",
         cavarretta_delta_2, "[0, D/10] m");
    need(roughness_cv >= 0 && roughness_cv <= 3, "particles.roughness_cv", roughness_cv, "[0, 3]");
    need(roughness_accuracy >= 1e-3 && roughness_accuracy <= 0.2, "particles.roughness_accuracy",
         roughness_accuracy, "[0.001, 0.2]");
    // the largest type's roughness is bounded like S_q
    need(roughness_types().S_q.back() <= 0.1 * D, "particles.roughness_cv", roughness_cv,
         "of a distribution whose roughest type stays below D/10");
  }

  // The spheres' roughness types (one, of S_q, without a spread); throws std::invalid_argument when
  // the accuracy needs more than rough::max_roughness_types types.
  RoughnessTypes roughness_types() const {
    return lognormal_types(S_q, roughness_cv, roughness_accuracy);
  }
  bool roughness_spread() const { return roughness_cv > 0 && S_q > 0; }

  // The LIGGGHTS normal model of the decks (pair_style gran model ..., wall/gran model ...).
  const char *normal_model() const { return cavarretta ? "rough/cavarretta" : "rough"; }
  // ... and its tangential model.
  const char *tangential_model() const { return tangential_total ? "history" : "rough"; }
  const char *tangential_form() const { return tangential_total ? "total" : "incremental"; }

  double E_p() const { return 2.0 * G_p * (1.0 + nu_p); }  // Young's modulus [Pa]
  double E_star() const {
    return effective_modulus(E_p(), nu_p, E_p(), nu_p);
  }  // Eq. 1, spheres and walls alike
  double R() const { return 0.5 * D; }
  double R_star_pair() const { return effective_radius(R(), R()); }  // Eq. 1: D/4
  double R_star_wall() const { return effective_radius(R()); }       // Eq. 1 with R_wall = infinity
  double mass() const { return rho_p * M_PI * D * D * D / 6.0; }
  double inertia() const { return 0.4 * mass() * R() * R(); }
  double k_T_ratio() const { return tangential_stiffness_ratio(nu_p); }  // Eq. 15
  // The law of sphere-sphere and sphere-wall contacts (Eqs. 3-12 with S_q* below Eq. 4).
  // (As contact_models/normal_model_rough.h builds them: Cavarretta's delta_2 is the same for
  // sphere-sphere and sphere-wall contacts.)
  Stages stages_for(double S_q_star) const {
    return cavarretta ? cavarretta_stages(S_q_star, cavarretta_delta_2)
                      : paper_stages(S_q_star, delta_1_coefficient, delta_2_coefficient);
  }
  Stages stages_pair() const { return stages_for(combined_roughness(S_q, S_q)); }
  Stages stages_wall() const { return stages_for(combined_roughness(S_q, S_q_wall)); }
  // With a spread of roughness (roughness_types()): the law between sphere types i and j (1-based, as
  // the decks number them), and between type i and a wall. One type: stages_pair(), stages_wall().
  Stages stages_types(int i, int j) const {
    const RoughnessTypes t = roughness_types();
    return stages_for(combined_roughness(t.S_q.at(i - 1), t.S_q.at(j - 1)));
  }
  Stages stages_type_wall(int i) const {
    return stages_for(combined_roughness(roughness_types().S_q.at(i - 1), S_q_wall));
  }
  // The smoothest pair of types: the stiffest contact at a given force, which bounds the time step.
  Stages stages_smoothest_pair() const { return stages_types(1, 1); }

  // A number in a message: six significant digits, as a person writes it ("0.5", "2.5e+10").
  static std::string number(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
  }
};

}  // namespace rough

#endif
