// lattice-chain: the FCC lattice's wave response from the linearised layer chain (docs/wave_analytic.md),
// written in the formats of decks/wave.liggghts (PREFIX.wave.txt, .walls.txt, .line.dump), so that the
// same postprocessors read both: a second code for the lattice, with its dispersion and wall contacts.
// Also prints the long-wave V_S and V_P of the lattice.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/cli.h"
#include "wave/analytic.h"
#include "wave/chain_dynamics.h"
#include "wave/plan.h"
#include "study/material_source.h"
#include "wave/pulse.h"

namespace {

const char *usage =
    "usage: lattice-chain --sigma PA [--layers-z N (default: the study's)] [--study FILE] [--S_q M] [--direction x|z] [--f HZ] [--A M] [--pulse cosine|hann]\n"
    "                     [--cycles N] [--dt S] [--t-end S] [--record-dt S] [--line-dt S] [--out PREFIX] [--long-wave-only]\n"
    "  FCC [001] lattice (4 x 4 spheres per layer) of the material of --study (default studies/paper.toml;\n"
    "  its pulse gives the defaults of --f and --A), pre-stressed to sigma' (docs/fcc_prestress.md) and\n"
    "  linearised; the transmitter wall moves by the deck's pulse. Writes PREFIX.wave.txt, .walls.txt, .line.dump.\n";

int run(const cli::Args &a) {
  const study::Study st = study::read_study(a.text("study", study::paper_study()));
  const wave::Material m = st.material_for(a.number("S_q", 0.0, 0.0, 1e-3));
  const double sigma = a.required("sigma", 1e-3, 1e12);
  const int layers = static_cast<int>(st.fcc_layers[2] > 0 ? a.number("layers-z", st.fcc_layers[2], 2, 1e6) : a.required("layers-z", 2, 1e6));
  const wave::FccChain k = wave::fcc_chain(m, sigma, layers);
  const wave::LongWave lw = wave::fcc_long_wave(k);
  std::printf("lattice-chain: S_q %.3g m, sigma' %.6g Pa, %d layers: long-wave V_S %.6g m/s, V_P %.6g m/s, G %.6g Pa, "
              "rho %.6g kg/m^3 (theta/gamma %.4f)\n",
              m.S_q, sigma, layers, lw.V_S, lw.V_P, lw.G, lw.rho, lw.theta_per_gamma);
  if (a.has("long-wave-only")) return 0;

  wave::Pulse p;
  p.shape = a.text("pulse", "cosine");
  p.f = a.number("f", st.frequency, 1, 1e9);
  p.A = a.number("A", 0.5 * st.double_amplitude, 1e-15, 1e-3);
  p.cycles = static_cast<int>(a.number("cycles", 3, 1, 100));
  p.check();
  const std::string direction = a.text("direction", "x");
  if (direction != "x" && direction != "z") throw cli::UsageError("--direction must be x (S-wave) or z (P-wave), got '" + direction + "'");
  const bool shear = direction == "x";
  const double H = k.geometry.H;
  const double V = shear ? lw.V_S : lw.V_P;
  const double dt = a.number("dt", 1e-9, 1e-14, 1e-5);
  const double t_end = a.number("t-end", wave::simulated_time(p.duration(), H, wave::lower_speed_bound(V, true)), 0, 10);
  const double record_dt = a.number("record-dt", 1e-7, dt, 1), line_dt = a.number("line-dt", 2e-7, dt, 1);
  const long record_every = std::max(1L, std::lround(record_dt / dt)), line_every = std::max(1L, std::lround(line_dt / dt));
  // keep the run finite: at most 2e8 steps and 1e7 records (the estimate in the message)
  if (t_end / dt > 2e8) throw cli::UsageError("--dt " + std::to_string(dt) + " s over " + std::to_string(t_end) + " s is " + std::to_string(t_end / dt) + " steps (more than 2e8)");
  if (t_end / std::fmin(record_dt, line_dt) > 1e7)
    throw cli::UsageError("--t-end " + std::to_string(t_end) + " s would write more than 1e7 records (about " +
                          std::to_string(static_cast<long>(t_end / line_dt * layers * 60 / 1e6)) + " MB); lower --t-end or raise --record-dt/--line-dt");
  const long steps = std::lround(t_end / dt);
  const std::string out = a.text("out", "chain");

  const int n_xy = 4, spheres = n_xy * n_xy;
  const double area = spheres * k.area;
  FILE *info = std::fopen((out + ".wave.txt").c_str(), "w");
  FILE *walls = std::fopen((out + ".walls.txt").c_str(), "w");
  FILE *line = std::fopen((out + ".line.dump").c_str(), "w");
  if (!info || !walls || !line) throw std::runtime_error("cannot write " + out + ".*");
  std::fprintf(info, "# wave run: %s (lattice-chain, linearised FCC layer chain)\nstate lattice-chain\narea %.17g\nz_bottom 0\nz_top %.17g\n"
                     "direction %s\nf %.17g\nA %.17g\npulse %s\nT_pulse %.17g\ndt %.17g\nstep0 0\nt_end %.17g\nS_q %.17g\n"
                     "mu_wave %.17g\nline 0 0 0 %d\nlong_wave_V_S %.17g\nlong_wave_V_P %.17g\n",
               out.c_str(), area, H, direction.c_str(), p.f, p.A, p.shape.c_str(), p.duration(), dt, t_end, m.S_q, st.mu_wave, layers, lw.V_S, lw.V_P);
  std::fclose(info);
  std::fprintf(walls, "# t[s] X_transmitter[m] F_bottom_x F_bottom_y F_bottom_z F_top_x F_top_y F_top_z [N] (lattice-chain)\n");

  wave::ChainState s(layers);
  wave::ChainLoads loads;
  const double N_wall_total = spheres * k.geometry.N_wall;
  const auto write = [&](long step) {
    const double t = step * dt;
    if (step % record_every == 0) {
      const double fb = spheres * loads.F_bottom_wall, ft = spheres * loads.F_top_wall;
      if (shear)
        std::fprintf(walls, "%.10g %.10g %.10g 0 %.10g %.10g 0 %.10g\n", t, p.X(t), fb, -N_wall_total, ft, N_wall_total);
      else
        std::fprintf(walls, "%.10g %.10g 0 0 %.10g 0 0 %.10g\n", t, p.X(t), -N_wall_total + fb, N_wall_total + ft);
    }
    if (step % line_every == 0) {
      std::fprintf(line, "ITEM: TIMESTEP\n%ld\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS pp pp ff\n0 %.10g\n0 %.10g\n0 %.10g\n"
                         "ITEM: ATOMS id z c_disp[1] c_disp[2] c_disp[3]\n",
                   step, layers, n_xy * k.geometry.d_xy, n_xy * k.geometry.d_xy, H);
      for (int n = 0; n < layers; ++n)
        std::fprintf(line, "%d %.10g %.10g 0 %.10g\n", n + 1, k.geometry.z_first + n * k.geometry.h, shear ? s.u[n] : 0.0, shear ? 0.0 : s.u[n]);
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
  std::printf("lattice-chain: %ld steps of %.3g s written to %s.{wave.txt,walls.txt,line.dump}\n", steps, dt, out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  return cli::run_tool(argc, argv, "lattice-chain", usage, {"sigma", "layers-z", "S_q", "study", "direction", "f", "A", "pulse", "cycles", "dt", "t-end", "record-dt", "line-dt", "out"}, {"long-wave-only"}, run);
}
