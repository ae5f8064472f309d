// lattice-chain: the FCC lattice's wave response from the linearised layer chain
// (docs/wave_analytic.md), written in the formats of decks/wave.liggghts (PREFIX.wave.txt,
// .walls.txt, .line.dump), so that the same postprocessors read both: a second code for the
// lattice, with its dispersion and wall contacts. Also prints the long-wave V_S and V_P of the
// lattice.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/tool.h"
#include "wave/analytic.h"
#include "wave/chain_dynamics.h"
#include "wave/plan.h"
#include "study/material_source.h"
#include "wave/pulse.h"

namespace {

struct Options {
  std::string study = study::paper_study(), direction = "x", pulse = "cosine", out = "chain";
  double S_q = 0, sigma = 0, f = -1, A = -1, dt = 1e-9, t_end = -1, record_dt = 1e-7,
         line_dt = 2e-7;
  int layers = -1, cycles = 3;
  std::vector<double> ratios;  // sigma_x / sigma_z, sigma_y / sigma_z (default: the study's)
  bool long_wave_only = false;
};

int run(const Options &o) {
  const study::Study st = study::read_study(o.study);
  const wave::Material m = st.material_for(o.S_q);
  const double sigma = o.sigma;
  if (o.layers < 0 && st.fcc_layers[2] == 0)
    throw tool::UsageError("--layers-z is required: " + o.study + " has no FCC lattice");
  const int layers = o.layers > 0 ? o.layers : st.fcc_layers[2];
  packing::StressRatios ratios = st.ratios;
  if (!o.ratios.empty()) ratios = {o.ratios[0], o.ratios[1]};
  const wave::FccChain k =
      wave::fcc_chain(m, sigma, layers, 4, ratios, o.direction == "y" ? 'y' : 'x');
  const wave::LongWave lw = wave::fcc_long_wave(k);
  std::printf(
      "lattice-chain: S_q %.3g m, sigma' %.6g Pa (sigma_x %.6g, sigma_y %.6g, sigma_z %.6g), %d "
      "layers: long-wave V_S %.6g m/s (polarised in %c), V_P %.6g m/s, G %.6g Pa, "
      "rho %.6g kg/m^3 (theta/gamma %.4f)\n",
      m.S_q, sigma, k.geometry.sigma[0], k.geometry.sigma[1], k.geometry.sigma[2], layers, lw.V_S,
      o.direction == "y" ? 'y' : 'x', lw.V_P, lw.G, lw.rho, lw.theta_per_gamma);
  if (o.long_wave_only) return 0;

  wave::Pulse p;
  p.shape = o.pulse;
  p.f = o.f > 0 ? o.f : st.frequency;
  p.A = o.A > 0 ? o.A : 0.5 * st.double_amplitude;
  p.cycles = o.cycles;
  p.check();
  const std::string direction = o.direction;
  const bool shear = direction != "z";
  // the chain's dispersion at the pulse's frequency (docs/wave_analytic.md, "Dispersion")
  const wave::Dispersion disp = wave::fcc_dispersion(k, shear, p.f);
  std::printf(
      "lattice-chain: dispersion at f = %.6g Hz: phase velocity %.6g m/s, group velocity %.6g m/s "
      "(acoustic branch up to %.6g Hz)\n",
      p.f, disp.phase, disp.group, disp.f_max);
  const double H = k.geometry.H;
  const double V = shear ? lw.V_S : lw.V_P;
  const double dt = o.dt;
  const double t_end =
      o.t_end > 0 ? o.t_end
                  : wave::simulated_time(p.duration(), H, wave::lattice_speed_bound * V);
  const double record_dt = std::fmax(o.record_dt, dt), line_dt = std::fmax(o.line_dt, dt);
  const long record_every = std::max(1L, std::lround(record_dt / dt)),
             line_every = std::max(1L, std::lround(line_dt / dt));
  // keep the run finite: at most 2e8 steps and 1e7 records (the estimate in the message)
  if (t_end / dt > 2e8)
    throw tool::UsageError("--dt " + study::readable(dt) + " s over " + study::readable(t_end) +
                           " s is " + study::readable(t_end / dt) + " steps (more than 2e8)");
  if (t_end / std::fmin(record_dt, line_dt) > 1e7)
    throw tool::UsageError("--t-end " + study::readable(t_end) +
                           " s would write more than 1e7 records (about " +
                           std::to_string(static_cast<long>(t_end / line_dt * layers * 60 / 1e6)) +
                           " MB); lower --t-end or raise --record-dt/--line-dt");
  const long steps = std::lround(t_end / dt);
  const std::string out = o.out;

  const int n_xy = 4, spheres = n_xy * n_xy;
  const double area = spheres * k.area;
  FILE *info = std::fopen((out + ".wave.txt").c_str(), "w");
  FILE *walls = std::fopen((out + ".walls.txt").c_str(), "w");
  FILE *line = std::fopen((out + ".line.dump").c_str(), "w");
  if (!info || !walls || !line) throw std::runtime_error("cannot write " + out + ".*");
  std::fprintf(info,
               "# wave run: %s (lattice-chain, linearised FCC layer chain)\nstate "
               "lattice-chain\narea %.17g\nz_bottom 0\nz_top %.17g\n"
               "direction %s\nf %.17g\nA %.17g\npulse %s\nT_pulse %.17g\ndt %.17g\nstep0 0\nt_end "
               "%.17g\nS_q %.17g\n"
               "mu_wave %.17g\nline 0 0 0 %d\nlong_wave_V_S %.17g\nlong_wave_V_P %.17g\n",
               out.c_str(), area, H, direction.c_str(), p.f, p.A, p.shape.c_str(), p.duration(), dt,
               t_end, m.S_q, st.mu_wave, layers, lw.V_S, lw.V_P);
  std::fclose(info);
  std::fprintf(walls,
               "# t[s] X_transmitter[m] F_bottom_x F_bottom_y F_bottom_z F_top_x F_top_y F_top_z "
               "[N] (lattice-chain)\n");

  wave::ChainState s(layers);
  wave::ChainLoads loads;
  const double N_wall_total = spheres * k.geometry.N_wall;
  const auto write = [&](long step) {
    const double t = step * dt;
    if (step % record_every == 0) {
      const double fb = spheres * loads.F_bottom_wall, ft = spheres * loads.F_top_wall;
      if (direction == "x")
        std::fprintf(walls, "%.10g %.10g %.10g 0 %.10g %.10g 0 %.10g\n", t, p.X(t), fb,
                     -N_wall_total, ft, N_wall_total);
      else if (direction == "y")
        std::fprintf(walls, "%.10g %.10g 0 %.10g %.10g 0 %.10g %.10g\n", t, p.X(t), fb,
                     -N_wall_total, ft, N_wall_total);
      else
        std::fprintf(walls, "%.10g %.10g 0 0 %.10g 0 0 %.10g\n", t, p.X(t), -N_wall_total + fb,
                     N_wall_total + ft);
    }
    if (step % line_every == 0) {
      std::fprintf(line,
                   "ITEM: TIMESTEP\n%ld\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS pp pp ff\n0 "
                   "%.10g\n0 %.10g\n0 %.10g\n"
                   "ITEM: ATOMS id z c_disp[1] c_disp[2] c_disp[3]\n",
                   step, layers, n_xy * k.geometry.d_x, n_xy * k.geometry.d_y, H);
      for (int n = 0; n < layers; ++n)
        std::fprintf(line, "%d %.10g %.10g %.10g %.10g\n", n + 1,
                     k.geometry.z_first + n * k.geometry.h, direction == "x" ? s.u[n] : 0.0,
                     direction == "y" ? s.u[n] : 0.0, shear ? 0.0 : s.u[n]);
    }
  };
  // velocity Verlet, the integrator of LIGGGHTS' nve/sphere
  wave::chain_loads(k, shear, s, p.X(0), loads);
  write(0);
  for (long step = 1; step <= steps; ++step) {
    for (int n = 0; n < layers; ++n) {
      s.v[n] += 0.5 * dt * loads.F[n] / k.m;
      s.omega[n] += 0.5 * dt * loads.M[n] / k.I;
      s.u[n] += dt * s.v[n];
      s.theta[n] += dt * s.omega[n];
    }
    wave::chain_loads(k, shear, s, p.X(step * dt), loads);
    for (int n = 0; n < layers; ++n) {
      s.v[n] += 0.5 * dt * loads.F[n] / k.m;
      s.omega[n] += 0.5 * dt * loads.M[n] / k.I;
    }
    write(step);
  }
  std::fclose(walls);
  std::fclose(line);
  std::printf("lattice-chain: %ld steps of %.3g s written to %s.{wave.txt,walls.txt,line.dump}\n",
              steps, dt, out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "lattice-chain: the FCC [001] lattice (4 x 4 spheres per layer) of the material of --study, "
      "pre-stressed\n"
      "to sigma' (docs/fcc_prestress.md) and linearised; the transmitter wall moves by the deck's "
      "pulse (defaults:\n"
      "the study's). Writes PREFIX.wave.txt, .walls.txt, .line.dump (a second code for the decks' "
      "waves)."};
  app.name("lattice-chain");
  Options o;
  app.add_option("--study", o.study,
                 "study file: material, pulse, layers (default studies/paper.toml)");
  app.add_option("--sigma", o.sigma, "mean stress p' [Pa] (isotropic: sigma')")
      ->required()
      ->check(CLI::Range(1e-3, 1e12));
  app.add_option("--layers-z", o.layers, "(001) layers (default: the study's)")
      ->check(CLI::Range(2, 1000000));
  app.add_option("--S_q", o.S_q, "RMS roughness of each surface [m]")->check(CLI::Range(0.0, 1e-3));
  app.add_option("--direction", o.direction, "x: S-wave, y: S-wave polarised in y, z: P-wave")
      ->check(CLI::IsMember({"x", "y", "z"}));
  app.add_option("--ratios", o.ratios,
                 "sigma_x / sigma_z and sigma_y / sigma_z (default: the study's stress.ratios)")
      ->expected(2)
      ->check(CLI::Range(0.2, 5.0));
  app.add_option("--f", o.f, "pulse frequency [Hz] (default: the study's)")
      ->check(CLI::Range(1.0, 1e9));
  app.add_option("--A", o.A, "half the double amplitude [m] (default: the study's)")
      ->check(CLI::Range(1e-15, 1e-3));
  app.add_option("--pulse", o.pulse, "cosine or hann")->check(CLI::IsMember({"cosine", "hann"}));
  app.add_option("--cycles", o.cycles, "periods under the Hann window")->check(CLI::Range(1, 100));
  app.add_option("--dt", o.dt, "time step [s]")->check(CLI::Range(1e-14, 1e-5));
  app.add_option("--t-end", o.t_end, "simulated time [s] (default: pulse + arrival + passage)")
      ->check(CLI::Range(1e-9, 10.0));
  app.add_option("--record-dt", o.record_dt, "wall records every [s]")
      ->check(CLI::Range(1e-14, 1.0));
  app.add_option("--line-dt", o.line_dt, "line records every [s]")->check(CLI::Range(1e-14, 1.0));
  app.add_option("--out", o.out, "output prefix");
  app.add_flag("--long-wave-only", o.long_wave_only, "print the long-wave values only");
  return tool::run(app, argc, argv, [&] { return run(o); });
}
