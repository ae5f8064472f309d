// LIGGGHTS tangential model `rough`: incremental tangential force with k_T from the current tangent
// normal stiffness (Eq. 15), Coulomb-limited at mu N, no partial slip (as in the paper).
//
//   F_T(t+dt) = R[F_T(t)] - k_T v_t dt,   |F_T| <= mu N
//
// R rotates the stored force into the current contact plane (projection, magnitude kept). Storing
// the force rather than the total displacement means a change of N (and so of k_T) changes only the
// increments, not the force already carried; stock `history` multiplies the whole stored
// displacement by the current stiffness, which makes F_T jump when N changes.
//
// k_T comes in sidata.kt from the normal model; only `rough` and `rough/cavarretta` put the tangent
// k_T there, so other normal models are refused at registration (register_rough_models.cpp).
// Property: coefficientFriction (peratomtypepair, the stock one), mu >= 0.
#ifdef TANGENTIAL_MODEL
TANGENTIAL_MODEL(TANGENTIAL_ROUGH, rough, 40)
#else
#ifndef TANGENTIAL_MODEL_ROUGH_H_
#define TANGENTIAL_MODEL_ROUGH_H_

#include <cmath>
#include <string>

#include "contact_models.h"
#include "global_properties.h"
#include "tangential_model_base.h"
#include "update.h"

namespace LIGGGHTS {
namespace ContactModels {

template <>
class TangentialModel<TANGENTIAL_ROUGH> : public TangentialModelBase {
 public:
  TangentialModel(LAMMPS *lmp, IContactHistorySetup *hsetup, ContactModelBase *c)
      : TangentialModelBase(lmp, hsetup, c) {
    // The stored force flips sign when i and j swap roles, hence newton flag "1".
    history_offset_ = hsetup->add_history_value("rough_tangential_force_x", "1");
    hsetup->add_history_value("rough_tangential_force_y", "1");
    hsetup->add_history_value("rough_tangential_force_z", "1");
  }

  void registerSettings(Settings &) {}
  void postSettings(IContactHistorySetup *, ContactModelBase *) {}

  void connectToProperties(PropertyRegistry &registry) {
    registry.registerProperty("coeffFrict", &MODEL_PARAMS::createCoeffFrict);
    registry.connect("coeffFrict", coeffFrict_, "tangential_model rough");
    const int ntypes = registry.max_type();
    for (int i = 1; i <= ntypes; ++i)
      for (int j = 1; j <= ntypes; ++j)
        if (!(coeffFrict_[i][j] >= 0.0) || !(coeffFrict_[i][j] <= 1e3)) {
          const std::string what = "tangential_model rough: coefficientFriction of types " + std::to_string(i) + "-" +
                                   std::to_string(j) + " is " + std::to_string(coeffFrict_[i][j]) +
                                   "; it must be a finite number >= 0 (Coulomb limit mu N)";
          error->all(FLERR, what.c_str());
        }
  }

  inline void surfacesIntersect(const SurfacesIntersectData &sidata, ForceData &i_forces,
                                ForceData &j_forces) {
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_TANGENTIAL_MODEL;
    double *const F = &sidata.contact_history[history_offset_];
    const double *en = sidata.en;

    if (sidata.computeflag && sidata.shearupdate) {
      // Rotate the stored force with the contact plane: drop its normal part, keep its magnitude.
      const double Fn_part = F[0] * en[0] + F[1] * en[1] + F[2] * en[2];
      if (Fn_part != 0.0) {
        for (int d = 0; d < 3; ++d) F[d] -= Fn_part * en[d];
        const double new_mag2 = F[0] * F[0] + F[1] * F[1] + F[2] * F[2];
        if (new_mag2 > 0.0) {
          // |F_old|/|F_new| = sqrt(1 + q), q = Fn_part^2/|F_new|^2 (the squared rotation angle,
          // ~1e-12 per step in the decks); 1 + q/2 is exact to O(q^2), below rounding for q < 1e-8.
          const double q = Fn_part * Fn_part / new_mag2;
          const double keep = q < 1e-8 ? 1.0 + 0.5 * q : std::sqrt(1.0 + q);
          for (int d = 0; d < 3; ++d) F[d] *= keep;
        }
      }
      // Increment with the current k_T (Eq. 15 of the current tangent k_N).
      const double dt = update->dt;
      F[0] -= sidata.kt * sidata.vtr1 * dt;
      F[1] -= sidata.kt * sidata.vtr2 * dt;
      F[2] -= sidata.kt * sidata.vtr3 * dt;
      // Coulomb limit: sliding at mu N, no partial slip.
      const double limit = coeffFrict_[sidata.itype][sidata.jtype] * std::fabs(sidata.Fn);
      const double mag2 = F[0] * F[0] + F[1] * F[1] + F[2] * F[2];
      if (mag2 > limit * limit) {
        const double shrink = limit > 0.0 ? limit / std::sqrt(mag2) : 0.0;
        for (int d = 0; d < 3; ++d) F[d] *= shrink;
      }
    }

    // Torque of the tangential force about each centre, at the contact point.
    const double tor1 = en[1] * F[2] - en[2] * F[1];
    const double tor2 = en[2] * F[0] - en[0] * F[2];
    const double tor3 = en[0] * F[1] - en[1] * F[0];
    if (sidata.is_wall) {
      const double a = sidata.area_ratio;
      for (int d = 0; d < 3; ++d) i_forces.delta_F[d] += F[d] * a;
      i_forces.delta_torque[0] -= sidata.cri * tor1 * a;
      i_forces.delta_torque[1] -= sidata.cri * tor2 * a;
      i_forces.delta_torque[2] -= sidata.cri * tor3 * a;
    } else {
      for (int d = 0; d < 3; ++d) {
        i_forces.delta_F[d] += F[d];
        j_forces.delta_F[d] -= F[d];
      }
      i_forces.delta_torque[0] -= sidata.cri * tor1;
      i_forces.delta_torque[1] -= sidata.cri * tor2;
      i_forces.delta_torque[2] -= sidata.cri * tor3;
      j_forces.delta_torque[0] -= sidata.crj * tor1;
      j_forces.delta_torque[1] -= sidata.crj * tor2;
      j_forces.delta_torque[2] -= sidata.crj * tor3;
    }
  }

  inline void surfacesClose(SurfacesCloseData &scdata, ForceData &, ForceData &) {
    if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_TANGENTIAL_MODEL;
    if (!scdata.contact_history) return;
    double *const F = &scdata.contact_history[history_offset_];
    F[0] = F[1] = F[2] = 0.0;
  }

  inline void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  inline void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

 private:
  int history_offset_ = 0;
  double **coeffFrict_ = NULL;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif
#endif
