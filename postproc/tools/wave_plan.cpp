// wave-plan: the numbers of a wave run through a saved state (scripts/wave.sh passes them to
// decks/wave.liggghts as an include file): the wall heights, the line of spheres in z from the
// transmitter (Fig. 5), the simulated time from an arrival estimated with the state's contact
// stiffness (analytic V of wave/analytic.h; the DEM wave of a random packing is slower, so its
// estimate is halved) instead of simulating dead time, the time step (auto: the state's critical
// step / 4) and the VTK interval (auto: every 1e-5 s, coarser so that a run writes at most about
// 150 MB of snapshots). The material, S_q, sigma' and packing come from the state's manifest.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "common/csv_reader.h"
#include "common/dump_reader.h"
#include "common/keyvalue.h"
#include "common/tool.h"
#include "study/material_source.h"
#include "study/names.h"
#include "study/type_variables.h"
#include "wave/analytic.h"
#include "wave/plan.h"
#include "wave/pulse.h"
#include "wave/reseat_step.h"

namespace {

using study::exact_number;
using study::short_number;

struct Plan {
  double z_bottom = 0, z_top = 0, line_x = 0, line_y = 0, line_radius = 0, V = 0, t_end = 0;
  std::size_t spheres = 0;
};

Plan plan_run(const std::string &state, const rough::Material &m, const std::string &packing,
              double sigma, const packing::StressRatios &ratios, const std::string &direction,
              const wave::Pulse &p, double speed_bound) {
  Plan out;
  const keyvalue::File walls(state + ".walls.txt");
  out.z_bottom = walls.number("z_bottom");
  out.z_top = walls.number("z_top");
  if (!(out.z_top > out.z_bottom))
    throw std::runtime_error(state + ".walls.txt: z_top must be above z_bottom");
  const csv::Table summary(state + ".summary.csv");
  const double e = summary.number(0, "void_ratio"), C_N = summary.number(0, "C_N");
  const auto frames = dump::read(state + ".atoms.dump");
  const dump::Frame &f = frames.back();
  const int cx = f.column("x"), cy = f.column("y"), cz = f.column("z");
  out.spheres = f.atoms.size();
  // the line: through the sphere of the lowest layer (within D/2 of the lowest centre) nearest the
  // box axis
  const double xm = 0.5 * (f.box[0][0] + f.box[0][1]), ym = 0.5 * (f.box[1][0] + f.box[1][1]);
  double z_low = HUGE_VAL;
  for (const auto &r : f.atoms) z_low = std::fmin(z_low, r[cz]);
  double best = HUGE_VAL;
  out.line_x = xm;
  out.line_y = ym;
  for (const auto &r : f.atoms) {
    if (r[cz] > z_low + 0.5 * m.D) continue;
    const double d2 = (r[cx] - xm) * (r[cx] - xm) + (r[cy] - ym) * (r[cy] - ym);
    if (d2 < best) {
      best = d2;
      out.line_x = r[cx];
      out.line_y = r[cy];
    }
  }
  if (packing == "fcc") {
    const double n_xy = std::round((f.box[0][1] - f.box[0][0]) /
                                   m.D);  // spheres per row (d_xy is within 0.1 % of D)
    const int layers = static_cast<int>(std::lround(f.atoms.size() / (n_xy * n_xy)));
    const wave::LongWave lw = wave::fcc_long_wave(
        wave::fcc_chain(m, sigma, layers, 4, ratios, direction == "y" ? 'y' : 'x'));
    out.V = direction == "z" ? lw.V_P : lw.V_S;
  } else {
    const wave::RandomAnalytic ra = wave::random_isotropic(m, sigma, e, C_N);
    out.V = direction == "z" ? ra.V_P : ra.V_S;  // (isotropic at the mean stress: an estimate)
  }
  const double H = out.z_top - out.z_bottom;
  out.t_end =
      wave::simulated_time(p.duration(), H, speed_bound * out.V);
  if (!(out.t_end > 0 && out.t_end < 10))
    throw std::runtime_error(state + ": the planned simulated time " + study::readable(out.t_end) +
                             " s is outside (0, 10) s (walls at " + study::readable(out.z_bottom) + " and " +
                             study::readable(out.z_top) + " m in " + state + ".walls.txt, V " + study::readable(out.V) + " m/s)");
  if (!(H < 1e3)) throw std::runtime_error(state + ".walls.txt: a wall distance of " + std::to_string(H) + " m is no sample");
  out.line_radius = 0.5 * m.D;
  return out;
}

// Rounded as the deck receives them (and as the shell driver wrote them before the planner
// existed).
double digits(double v, int n) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*g", n, v);
  return std::strtod(buffer, nullptr);
}
double three_digits(double v) {
  return digits(v, 3);
}

// The include file of decks/wave.liggghts from the run's inputs (study-plan wave) and the state's
// critical step (critical-timestep --csv).
int write_include(const std::string &inputs_path, const std::string &critical_path,
                  const std::string &include_path) {
  const toml::table inputs = study::parse_toml(inputs_path);
  const std::string state = inputs["state"]["prefix"].value_or<std::string>("");
  const toml::table state_manifest = study::read_manifest(state);
  const rough::Material m = study::read_material(state_manifest, state + ".manifest.toml");
  const std::string packing = study::state_packing(state_manifest, state + ".manifest.toml");
  const double sigma = study::state_stress(state_manifest, state + ".manifest.toml");
  const auto w = inputs["wave"];
  const auto need = [&](const char *key) {
    const auto v = w[key].value<double>();
    if (!v) throw std::runtime_error(inputs_path + ": no wave." + key);
    return *v;
  };
  wave::Pulse p;
  p.shape = w["pulse"].value_or<std::string>("");
  p.f = need("frequency");
  p.A = need("amplitude");
  p.cycles = static_cast<int>(need("cycles"));
  p.check();
  const std::string direction = w["direction"].value_or<std::string>("");
  // wave.speed_bound: the slowest the wave may be, as a fraction of the analytic V (wave/plan.h)
  const double speed_bound = need("speed_bound");
  if (!(speed_bound >= 0.1 && speed_bound <= 1))
    throw std::runtime_error(inputs_path + ": wave.speed_bound must be in [0.1, 1], got " +
                             study::readable(speed_bound));
  const Plan plan =
      plan_run(state, m, packing == "fcc" ? "fcc" : "random", sigma,
               study::state_ratios(state_manifest, state + ".manifest.toml"), direction, p,
               speed_bound);

  const double dt_crit = csv::Table(critical_path).number(0, "dt_critical");
  const std::string dt_request = w["time_step"].value_or<std::string>("");
  // auto: the study's fraction of the critical step of velocity Verlet (wave.critical_fraction,
  // default 1/4; README, time step: on the lattice V_S is within 0.06 % of the 1e-9 s result at
  // dt_crit/4 and 0.11 % at dt_crit/2; on random packings dt_crit/2 moves it by 0.03 % at most).
  double dt = 0;
  if (dt_request == "auto") {
    const double fraction = w["critical_fraction"].value_or(0.0);
    if (!(fraction > 0 && fraction < 1))
      throw std::runtime_error(inputs_path +
                               ": wave.critical_fraction must be in (0, 1) with time_step auto");
    dt = three_digits(dt_crit * fraction);
  } else {
    dt = std::strtod(dt_request.c_str(), nullptr);
  }
  if (!(dt > 0))
    throw std::runtime_error(inputs_path + ": wave.time_step must be auto or a step > 0 s");
  if (dt >= dt_crit)
    std::fprintf(stderr,
                 "wave-plan: WARNING: time step %s s is not below the critical step %s s of this "
                 "state (velocity Verlet is unstable)\n",
                 short_number(dt).c_str(), short_number(dt_crit).c_str());
  const double t_end = digits(plan.t_end, 6), V_estimate = digits(plan.V, 6);
  const double steps = t_end / dt;
  if (steps > 2e9)
    throw std::runtime_error("the run would take " + short_number(steps) + " steps of " +
                             short_number(dt) + " s (more than 2e9); raise the time step");
  const std::string vtk_request = w["vtk_interval"].value_or<std::string>("");
  // auto: binary .vtu take about 90 bytes per sphere; at most ~150 MB of snapshots, at least every
  // 1e-5 s apart
  const double vtk_dt = vtk_request == "auto"
                            ? three_digits(std::fmax(t_end * plan.spheres * 90 / 1.5e8, 1e-5))
                            : std::strtod(vtk_request.c_str(), nullptr);
  if (vtk_dt > 0 && t_end / vtk_dt > 1e5)
    throw std::runtime_error("more than 1e5 VTK snapshots: raise --vtk-dt");

  std::ofstream f(include_path);
  const auto number = [&](const char *name, double v, const char *comment) {
    f << "variable " << name << " index " << exact_number(v) << "   # " << comment << "\n";
  };
  const auto word = [&](const char *name, const std::string &v, const char *comment) {
    f << "variable " << name << " index " << v << "   # " << comment << "\n";
  };
  f << "# wave run planned by wave-plan from " << inputs_path << " and " << critical_path
    << "; do not edit\n";
  number("G_p", m.G_p, "particle shear modulus [Pa]");
  number("nu_p", m.nu_p, "[-]");
  number("E_p", m.E_p(), "Young's modulus [Pa]");
  number("rho_p", m.rho_p, "[kg/m^3]");
  number("D", m.D, "[m]");
  number("S_q", m.S_q, "RMS roughness of each sphere surface [m]");
  number("S_q_wall", m.S_q_wall, "RMS roughness of the walls [m]");
  number("delta_1_coefficient", m.delta_1_coefficient, "delta_1 / S_q*");
  number("delta_2_coefficient", m.delta_2_coefficient, "delta_2 / S_q*");
  word("normal_model", m.normal_model(), "LIGGGHTS normal model (law.model)");
  word("tangential_model", m.tangential_model(), "LIGGGHTS tangential model (law.tangential_form)");
  number("cavarretta_delta_2", m.cavarretta_delta_2, "delta_2 of rough/cavarretta [m] (Eq. 8)");
  number("mu_wave", need("friction"), "friction during the wave [-]");
  f << study::type_variables(m, need("friction"), 0);
  word("direction", direction, "x: S-wave, y: S-wave polarised in y, z: P-wave");
  number("f", p.f, "pulse frequency [Hz]");
  number("A", p.A, "half the double amplitude [m]");
  word("pulse", p.shape, "cosine (paper) or hann");
  number("cycles", p.cycles, "periods under the Hann window");
  number("dt", dt,
         ("time step [s] (" + dt_request + "; critical " + short_number(dt_crit) + " s)").c_str());
  number("t_end", t_end, "simulated time [s]");
  number("V_estimate", V_estimate, "analytic wave velocity of the state [m/s]");
  number("z_bottom", plan.z_bottom, "transmitter wall [m]");
  number("z_top", plan.z_top, "receiver wall [m]");
  number("line_x", plan.line_x, "the line of spheres in z [m]");
  number("line_y", plan.line_y, "[m]");
  number("line_radius", plan.line_radius, "[m]");
  number("vtk_dt", vtk_dt, "VTK snapshot interval [s] (0: none)");
  // Re-seating (random states, saved on primitive walls, start on the wave's mesh walls): viscous
  // damping of time constant reseat_tau, for reseat_max_time, or, with
  // reseat_quiet > 0, checked every 1e-4 s and ended once the kinetic energy is below reseat_quiet of
  // the pulse's work W (the deck's stability guard). (Damping removes the waves the new walls start
  // within tau; what remains is the slow creep of the overdamped sample, whose energy fell 2-4 times
  // per 0.25 ms at 10 MPa: measured in docs/paper/runs.md.)
  // (study-plan wave: reseat_time for the fixed re-seating, reseat_max_time and reseat_quiet for the
  // criterion)
  // Its step: wave/reseat_step.h (absent in the waves made before the rule had a name: "damping").
  const bool quiet_criterion = w["reseat_quiet"].value<double>().has_value();
  const double reseat_tau = w["reseat_damping_time"].value_or(wave::default_reseat_tau),
               reseat_check = 1e-4,
               reseat_max = need(quiet_criterion ? "reseat_max_time" : "reseat_time");
  const std::string reseat_rule = w["reseat_step"].value_or<std::string>("damping");
  if (!wave::is_reseat_rule(reseat_rule))
    throw std::runtime_error(inputs_path + ": wave.reseat_step must be " + wave::reseat_rule_names +
                             ", got '" + reseat_rule + "'");
  // The slow modes' relaxation before it (wave.reseat_relax_time, absent: none), in the same steps,
  // those of the stiffer of the two dampings. Given in transits (wave.reseat_relax_transits), its time
  // is that many L / V_estimate, and it must still last ten of its damping times (wave/reseat_step.h).
  const double relax_transits = reseat_max > 0 ? w["reseat_relax_transits"].value_or(0.0) : 0.0,
               relax_tau = w["reseat_relax_damping_time"].value_or(wave::default_relax_tau),
               relax_time = reseat_max <= 0      ? 0.0
                            : relax_transits > 0 ? relax_transits * (plan.z_top - plan.z_bottom) / plan.V
                                                 : w["reseat_relax_time"].value_or(0.0);
  if (relax_transits > 0 && !wave::reseat_settles(relax_tau, relax_time))
    throw std::runtime_error(inputs_path + ": wave.reseat_relax_transits = " +
                             study::readable(relax_transits) + " is " + study::readable(relax_time) +
                             " s at this state's V estimate " + study::readable(plan.V) +
                             " m/s, less than ten of its damping times (" + study::readable(relax_tau) +
                             " s): raise it");
  const double reseat_dt = three_digits(wave::reseat_step(
      reseat_rule, relax_time > 0 ? std::fmin(reseat_tau, relax_tau) : reseat_tau, dt_crit, dt));
  number("reseat_tau", reseat_tau, "damping time constant of the re-seating [s]");
  number("reseat_relax_tau", relax_tau, "damping time constant of the slow modes' relaxation [s]");
  number("reseat_relax_steps", relax_time > 0 ? std::ceil(relax_time / reseat_dt - 1e-9) : 0.0,
         "damped steps of the slow modes' relaxation before the re-seating (0: none)");
  number("reseat_dt", reseat_dt, "time step of the re-seating [s]");
  number("reseat_steps", reseat_max > 0 ? std::ceil(reseat_max / reseat_dt - 1e-9) : 0.0,
         "damped steps on the new mesh walls (reseat_max_time / reseat_dt; the most with reseat_quiet)");
  number("reseat_check_steps", std::ceil(reseat_check / reseat_dt - 1e-9),
         "damped steps between checks of the kinetic energy (1e-4 s)");
  number("reseat_quiet", quiet_criterion ? need("reseat_quiet") : 0.0,
         "the re-seating ends below this kinetic energy / the pulse's work [-] (0: after reseat_steps)");
  number("energy_dt", need("energy_interval"), "energy record interval [s] (0: none)");
  if (!f) throw std::runtime_error("cannot write " + include_path);
  std::printf("%s-wave, V estimate %s m/s, %s s simulated in steps of %s s\n", direction.c_str(),
              short_number(three_digits(plan.V)).c_str(), short_number(t_end).c_str(),
              short_number(dt).c_str());
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{"wave-plan: the numbers of a wave run through a saved state"};
  app.name("wave-plan");
  std::string state, packing, direction = "x", pulse = "cosine", inputs, critical, include;
  double sigma = -1, S_q = -1, f = -1;
  int cycles = 3;
  app.add_option("--state", state, "prefix of the saved state (legacy mode: prints key=value)");
  app.add_option("--packing", packing, "fcc|random (checked against the state)")
      ->check(CLI::IsMember({"fcc", "random"}));
  app.add_option("--sigma", sigma, "checked against the state [Pa]");
  app.add_option("--S_q", S_q, "checked against the state [m]");
  app.add_option("--direction", direction, "x, y or z")->check(CLI::IsMember({"x", "y", "z"}));
  app.add_option("--f", f, "pulse frequency [Hz]")->check(CLI::Range(1.0, 1e9));
  app.add_option("--pulse", pulse, "cosine or hann")->check(CLI::IsMember({"cosine", "hann"}));
  app.add_option("--cycles", cycles, "periods under the Hann window")->check(CLI::Range(1, 100));
  app.add_option("--inputs", inputs, "planning mode: the run's inputs (study-plan wave)");
  app.add_option("--critical", critical, "planning mode: critical-timestep --csv of the state");
  app.add_option("--include", include, "planning mode: the include file to write");
  return tool::run(app, argc, argv, [&] {
    if (!inputs.empty()) {
      if (critical.empty() || include.empty())
        throw tool::UsageError("--inputs needs --critical and --include");
      return write_include(inputs, critical, include);
    }
    if (state.empty()) throw tool::UsageError("--state (or --inputs) is required");
    const toml::table manifest = study::read_manifest(state);
    const rough::Material m = study::read_material(manifest, state + ".manifest.toml");
    const std::string kind =
        study::state_packing(manifest, state + ".manifest.toml") == "fcc" ? "fcc" : "random";
    const double state_sigma = study::state_stress(manifest, state + ".manifest.toml");
    if (sigma >= 0) study::agree("--sigma", sigma, state_sigma, state + ".manifest.toml");
    if (S_q >= 0) study::agree("--S_q", S_q, m.S_q, state + ".manifest.toml");
    if (!packing.empty() && packing != kind)
      throw tool::UsageError("--packing " + packing + " differs from the state's " + kind);
    wave::Pulse p;
    p.shape = pulse;
    p.f = f > 0 ? f : study::read_study(study::paper_study()).frequency;
    p.cycles = cycles;
    p.check();
    const Plan plan = plan_run(state, m, kind, state_sigma,
                               study::state_ratios(manifest, state + ".manifest.toml"), direction, p,
                               wave::default_speed_bound(kind == "fcc"));
    std::printf(
        "z_bottom=%.17g\nz_top=%.17g\nline_x=%.17g\nline_y=%.17g\nline_radius=%.17g\nV_estimate=%."
        "6g\nt_end=%.6g\n",
        plan.z_bottom, plan.z_top, plan.line_x, plan.line_y, plan.line_radius, plan.V, plan.t_end);
    return 0;
  });
}
