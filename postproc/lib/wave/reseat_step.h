// The re-seating's time step (random states, saved on primitive walls, are relaxed on the wave deck's
// mesh walls under viscous damping of time constant tau before the pulse), by the rule a wave's
// manifest names (wave.reseat_step; study-plan wave checks the name, wave-plan takes the step):
//   "half_critical" (the default): half the state's critical step, at most tau / 20. Velocity Verlet
//     is as stable as the paper's random waves at dt_crit / 2; the damping adds 1 / (2 tau omega_max)
//     < 0.03 to the damping ratio of the fastest mode at paper scale, and at dt / tau <= 0.05 it is
//     integrated to a few percent of its rate, which moves the end of a 100-tau relaxation by nothing
//     V_S shows (docs/paper/runs.md, fifteenth session). Not the wave's own step: a wave run with
//     --dt 2e-8 would re-seat in 100,000 steps.
//   "damping": the first rule, tau / 40 and at most a third of the critical step; the waves made
//     before the fifteenth session (their manifests have no reseat_step).
//   "wave": the wave's own step, at most tau / 20 and at least half the critical step (so that a
//     wave run with a fine --dt re-seats as "half_critical" does): with the random waves' 0.7 of the
//     critical step it takes a fifth fewer steps than "half_critical" (0.79 of them on 54 RLP waves
//     of the paper-fit size, where tau / 20 caps the low stresses' step), and on those waves (4 ms
//     of relaxation and the 2 ms re-seating) it moved V_S,P-P by -0.12..+0.27 % (mean +0.004 %) and
//     V_S,dL/dt by 0.012 % at most, with no answer lost or gained (docs/paper/fit.md, twenty-eighth
//     session).
#ifndef LIGGGHTS_ROUGH_WAVE_RESEAT_STEP_H
#define LIGGGHTS_ROUGH_WAVE_RESEAT_STEP_H

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace wave {

// The re-seating's damping time constant tau [s] (wave.reseat_damping_time; each sphere is damped by
// m / tau): 2e-5 s by default, with which every wave of the paper-scale runs was made. It damps the
// contacts' vibrations within a few steps, but it overdamps the sample's slowest modes: a shear mode
// of angular frequency omega relaxes at omega^2 tau, so a 143 D column's first mode (about 400 Hz at
// 0.1 MPa, V / 2L) relaxes by about a quarter in 2 ms and swings, once the damping is removed, under
// the pulse (derived in docs/reseat_relaxation.md; measured in docs/paper/fit.md, twenty-seventh
// session). A wave's manifest names tau only when it differs from the default, so the waves made
// before the key existed are the same inputs.
constexpr double default_reseat_tau = 2e-5;

// The slow modes' relaxation before it (wave.reseat_relax_time, none by default; its time constant
// wave.reseat_relax_damping_time): a milder damping that lets the slowest modes relax within a few ms
// (overdamped modes at omega^2 tau, underdamped ones at 1 / (2 tau); docs/reseat_relaxation.md),
// after which the re-seating's own damping stops the creep the milder one leaves (at 10 MPa 5 times
// faster under a 5 times milder damping). 1e-4 s: 4 ms of it left 12-13 Pa of the swing's 16-70 Pa
// at the receiver of two 0.1 MPa RLP states (docs/paper/fit.md, twenty-seventh session).
constexpr double default_relax_tau = 1e-4;

// Whether a re-seating of `time` seconds at damping time constant tau lasts the ten damping times
// that settle the walls' start (the study file's and the planner's check of the same rule).
inline bool reseat_settles(double tau, double time) { return tau <= 0.1 * time; }

// The rules' names, one list for the study file (wave.reseat_step), the planners (--reseat-step) and
// their messages.
inline const std::set<std::string> &reseat_rules() {
  static const std::set<std::string> rules{"half_critical", "damping", "wave"};
  return rules;
}
constexpr const char *reseat_rule_names = "half_critical, damping or wave";
inline bool is_reseat_rule(const std::string &rule) { return reseat_rules().count(rule) > 0; }

// The step [s] before the planner's rounding (dt_wave: the wave's own step, for "wave").
inline double reseat_step(const std::string &rule, double tau, double dt_critical, double dt_wave) {
  if (rule == "half_critical") return std::fmin(tau / 20, dt_critical / 2);
  if (rule == "damping") return std::fmin(tau / 40, dt_critical / 3);
  if (rule == "wave") return std::fmin(tau / 20, std::fmax(dt_wave, dt_critical / 2));
  throw std::invalid_argument(std::string("wave.reseat_step must be ") + reseat_rule_names +
                              ", got '" + rule + "'");
}

}  // namespace wave

#endif
