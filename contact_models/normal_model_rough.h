// LIGGGHTS normal models `rough` (the paper's three-stage law, Eqs. 3-12) and `rough/cavarretta`
// (delta_1 = 0, no asperity stage, delta_2 given; the paper's reduction of its law to Cavarretta et
// al.).
//
// Glue only: the force law is contact_models/rough_law.h. Properties (SI units):
//   youngsModulus, poissonsRatio    peratomtype  (stock LIGGGHTS properties)       [Pa], [-]
//   surfaceRoughness                peratomtype  RMS roughness S_q of each type   [m], >= 0
//   roughnessDelta1Coefficient      scalar, optional (default 0.82): delta_1 = k1 S_q*   [-]
//   (rough) roughnessDelta2Coefficient      scalar, optional (default 1.24): delta_2 = k2 S_q* [-]
//   (rough) cavarrettaDelta2                scalar, required by rough/cavarretta: delta_2 (Eq. 8)
//   [m]
// Setting: `normalDampingRatio z` (default 0 = no damping): viscous force -2 z sqrt(m_eff k_N) v_n.
//   preparationDampingRatio         scalar, optional (default 0): added to normalDampingRatio while
//   the
//                                   fix exists. A device for preparation decks: it is read at every
//                                   run's set-up, so `unfix` removes it, and a restart file carries
//                                   no fixes, so a state saved from a damped preparation is
//                                   undamped when read again.
//
// sidata.kn is the TANGENT stiffness dN/d(delta) (stock models pass a secant one); sidata.kt is
// k_T = (4 G*/E*) k_N, i.e. Eq. 15 for equal materials, for the tangential model `rough`.
#ifdef NORMAL_MODEL
NORMAL_MODEL(ROUGH, rough, 40)
NORMAL_MODEL(ROUGH_CAVARRETTA, rough / cavarretta, 41)
#else
#ifndef NORMAL_MODEL_ROUGH_H_
#define NORMAL_MODEL_ROUGH_H_

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "contact_models.h"
#include "error.h"
#include "fix_property_global.h"
#include "global_properties.h"
#include "input.h"
#include "modify.h"
#include "normal_model_base.h"
#include "rough_law.h"

namespace LIGGGHTS {
namespace ContactModels {

class RoughNormalModelCore : public NormalModelBase {
 public:
  RoughNormalModelCore(LAMMPS *lmp, IContactHistorySetup *hsetup, ContactModelBase *c,
                       bool cavarretta)
      : NormalModelBase(lmp, hsetup, c),
        cavarretta_(cavarretta),
        caller_(cavarretta ? "model rough/cavarretta" : "model rough") {
    // Per-contact memo of the last exact power evaluation (rough::normal_contact_memo): a cache,
    // not state; the force is the law's to rounding whatever it holds. Symmetric in i and j, hence
    // newton flag "0".
    memo_offset_ = hsetup->add_history_value("rough_memo_stage", "0");
    hsetup->add_history_value("rough_memo_x_ref", "0");
    hsetup->add_history_value("rough_memo_inv_x_ref", "0");
    hsetup->add_history_value("rough_memo_p_ref", "0");
  }

  void registerSettings(Settings &settings) {
    check_setting_text("normalDampingRatio");
    settings.registerDoubleSetting("normalDampingRatio", damping_ratio_, 0.0);
  }

  void postSettings(IContactHistorySetup *, ContactModelBase *) {
    if (!(damping_ratio_ >= 0.0) || !std::isfinite(damping_ratio_))
      error_all(
          "normalDampingRatio must be a finite number >= 0 (critical damping ratio, dimensionless; "
          "0 = off)");
  }

  void connectToProperties(PropertyRegistry &registry) {
    registry.registerProperty("youngsModulus", &MODEL_PARAMS::createYoungsModulus);
    registry.registerProperty("poissonsRatio", &MODEL_PARAMS::createPoissonsRatio);
    double *E = NULL, *nu = NULL;
    registry.connect("youngsModulus", E, caller_.c_str());
    registry.connect("poissonsRatio", nu, caller_.c_str());

    device_damping_ratio_ = optional_scalar("preparationDampingRatio", 0.0);
    if (!(device_damping_ratio_ >= 0.0) || !std::isfinite(device_damping_ratio_))
      error_all(
          "preparationDampingRatio must be a finite number >= 0 (critical damping ratio, "
          "dimensionless; 0 = off)");

    const int ntypes = registry.max_type();
    const std::vector<double> S_q = per_type_roughness(ntypes);
    double k1 = rough::default_delta_1_coefficient, k2 = rough::default_delta_2_coefficient,
           cav_delta_2 = 0.0;
    if (cavarretta_) {
      cav_delta_2 =
          required_scalar("cavarrettaDelta2", "delta_2 of the Cavarretta model (Eq. 8) in m, >= 0");
      if (!(cav_delta_2 >= 0.0)) error_all("cavarrettaDelta2 must be >= 0 m (delta_2 of Eq. 8)");
    } else {
      k1 = optional_scalar("roughnessDelta1Coefficient", k1);
      k2 = optional_scalar("roughnessDelta2Coefficient", k2);
      if (!(k1 >= 0.0))
        error_all("roughnessDelta1Coefficient must be >= 0 (delta_1 = k1 S_q*, paper: 0.82)");
      if (!(k2 >= 0.0))
        error_all("roughnessDelta2Coefficient must be >= 0 (delta_2 = k2 S_q*, paper: 1.24)");
    }

    // Stage boundaries depend on S_q* only (rough_law.h), so they are built once per type pair
    // here.
    stride_ = ntypes + 1;
    stages_.assign(stride_ * stride_, rough::Stages());
    E_star_.assign(stride_ * stride_, 0.0);
    kt_over_kn_.assign(stride_ * stride_, 0.0);
    for (int i = 1; i <= ntypes; ++i)
      for (int j = 1; j <= ntypes; ++j) {
        const int ij = i * stride_ + j;
        const double Sq_star = rough::combined_roughness(S_q[i], S_q[j]);
        stages_[ij] = cavarretta_ ? rough::cavarretta_stages(Sq_star, cav_delta_2)
                                  : rough::paper_stages(Sq_star, k1, k2);
        E_star_[ij] = rough::effective_modulus(E[i], nu[i], E[j], nu[j]);
        kt_over_kn_[ij] = rough::tangential_stiffness_ratio(E[i], nu[i], E[j], nu[j]);
      }
  }

  double stressStrainExponent() { return 1.5; }

  inline void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces,
                                ForceData &j_forces) {
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_NORMAL_MODEL;
    const int ij = sidata.itype * stride_ + sidata.jtype;
    // sqrt(R*) is recomputed only when the radii change (never, for the paper's uniform spheres).
    // Walls are R = infinity (Eq. 1), so R* is the particle radius.
    const double radj = sidata.is_wall ? 0.0 : sidata.radj;
    if (sidata.radi != cached_radi_ || radj != cached_radj_) {
      cached_radi_ = sidata.radi;
      cached_radj_ = radj;
      cached_sqrt_R_star_ =
          std::sqrt(sidata.is_wall ? sidata.radi : sidata.radi * radj / (sidata.radi + radj));
    }
    const rough::NormalContact contact =
        rough::normal_contact_memo(stages_[ij], E_star_[ij] * cached_sqrt_R_star_, sidata.deltan,
                                   &sidata.contact_history[memo_offset_]);

    double Fn = contact.N;
    double gamman = 0.0;
    const double damping_ratio = damping_ratio_ + device_damping_ratio_;
    if (damping_ratio > 0.0) {
      gamman = 2.0 * damping_ratio * std::sqrt(sidata.meff * contact.k_N);
      Fn -= gamman * sidata.vn;
      if (Fn < 0.0) Fn = 0.0;  // the law has no adhesion; damping must not pull surfaces together
    }
    sidata.Fn = Fn;
    sidata.kn = contact.k_N;
    sidata.kt = kt_over_kn_[ij] * contact.k_N;
    sidata.gamman = gamman;
    sidata.gammat = 0.0;

    const double scale = sidata.is_wall ? Fn * sidata.area_ratio : Fn;
    for (int d = 0; d < 3; ++d) i_forces.delta_F[d] += scale * sidata.en[d];
    if (!sidata.is_wall)
      for (int d = 0; d < 3; ++d) j_forces.delta_F[d] -= scale * sidata.en[d];
  }

  inline void surfacesClose(SurfacesCloseData &scdata, ForceData &, ForceData &) {
    if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_NORMAL_MODEL;
  }
  inline void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  inline void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

 private:
  void error_all(const std::string &what) { error->all(FLERR, (caller_ + ": " + what).c_str()); }

  FixPropertyGlobal *find_global(const char *name, const char *style) {
    return static_cast<FixPropertyGlobal *>(
        modify->find_fix_property(name, "property/global", style, 0, 0, caller_.c_str(), false));
  }

  std::vector<double> per_type_roughness(int ntypes) {
    FixPropertyGlobal *fix = find_global("surfaceRoughness", "peratomtype");
    if (!fix)
      error_all(
          "missing per-type roughness; define 'fix ID all property/global surfaceRoughness "
          "peratomtype S_q1 ... S_qN' "
          "(RMS roughness S_q of each atom type, in m, >= 0; walls use the roughness of their "
          "type)");
    if (fix->size_vector != ntypes) {
      std::ostringstream msg;
      msg << "surfaceRoughness has " << fix->size_vector << " values but there are " << ntypes
          << " atom types; give one S_q (m) per type";
      error_all(msg.str());
    }
    std::vector<double> S_q(ntypes + 1, 0.0);
    for (int t = 1; t <= ntypes; ++t) {
      S_q[t] = fix->compute_vector(t - 1);
      // (at most 1 m: no sphere has a larger surface roughness, and S_q* = (S_q1^2 + S_q2^2)^0.5 of
      // finite values near 1e154 would overflow)
      if (!(S_q[t] >= 0.0) || !(S_q[t] <= 1.0)) {
        std::ostringstream msg;
        msg << "surfaceRoughness of type " << t << " is " << S_q[t]
            << " m; it must be finite and >= 0 m (and at most 1 m)";
        error_all(msg.str());
      }
    }
    return S_q;
  }

  // LIGGGHTS' DoubleSetting reads its value with atof and takes the next argument whether or not
  // there is one, so 'abc' would be 0, '0.3xyz' 0.3 and a missing value whatever lies past the
  // argument list. registerSettings runs before that parse, while the input's arguments are those
  // of the command that names the model (pair_style gran or fix wall/gran), so the text is checked
  // here, whole, first.
  void check_setting_text(const char *name) {
    for (int k = 0; k < input->narg; ++k) {
      if (std::strcmp(input->arg[k], name) != 0) continue;
      if (k + 1 >= input->narg)
        error_all(std::string(name) + " has no value (give a finite number >= 0, e.g. '" + name +
                  " 0.3')");
      const char *text = input->arg[k + 1];
      char *end = nullptr;
      errno = 0;
      const double v = std::strtod(text, &end);
      if (end == text || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        error_all(std::string(name) + " '" + text +
                  "' is not a number (give a finite number >= 0, e.g. '" + name + " 0.3')");
    }
  }

  // A property given with another style than 'scalar' (e.g. one value per type) is not found by
  // the scalar lookup and would be ignored in silence: it is refused instead.
  void refuse_other_styles(const char *name) {
    // (find_fix_property matches 'peratomtype' as 'vector' and 'peratomtypepair' as 'matrix')
    const char *styles[][2] = {{"vector", "vector or peratomtype"},
                               {"matrix", "matrix or peratomtypepair"}};
    for (const auto &style : styles)
      if (find_global(name, style[0]))
        error_all(std::string(name) + " must be one value for all types: 'fix ID all " +
                  "property/global " + name + " scalar VALUE' (given as " + style[1] + ")");
  }

  double optional_scalar(const char *name, double fallback) {
    FixPropertyGlobal *fix = find_global(name, "scalar");
    if (!fix) refuse_other_styles(name);
    return fix ? fix->compute_scalar() : fallback;
  }

  double required_scalar(const char *name, const char *meaning) {
    FixPropertyGlobal *fix = find_global(name, "scalar");
    if (!fix) refuse_other_styles(name);
    if (!fix)
      error_all(std::string("missing 'fix ID all property/global ") + name +
                " scalar VALUE': " + meaning);
    return fix->compute_scalar();
  }

  const bool cavarretta_;
  const std::string caller_;
  double damping_ratio_ = 0.0;
  double device_damping_ratio_ = 0.0;
  double cached_radi_ = -1.0, cached_radj_ = -1.0, cached_sqrt_R_star_ = 0.0;
  int stride_ = 0;
  int memo_offset_ = 0;
  std::vector<rough::Stages> stages_;  // per type pair [i * stride_ + j]
  std::vector<double> E_star_;         // E* of Eq. 1 [Pa]
  std::vector<double> kt_over_kn_;     // k_T / k_N (Eq. 15)
};

template <>
class NormalModel<ROUGH> : public RoughNormalModelCore {
 public:
  NormalModel(LAMMPS *lmp, IContactHistorySetup *hsetup, ContactModelBase *c)
      : RoughNormalModelCore(lmp, hsetup, c, false) {}
};

template <>
class NormalModel<ROUGH_CAVARRETTA> : public RoughNormalModelCore {
 public:
  NormalModel(LAMMPS *lmp, IContactHistorySetup *hsetup, ContactModelBase *c)
      : RoughNormalModelCore(lmp, hsetup, c, true) {}
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif
#endif
