// wave-phase: the phase velocity of a wave run at its driving frequency (or --f), from the
// displacement traces along the line (wave/phase_velocity.h; docs/wave_analytic.md, "Dispersion"):
// what the lattice's dispersion relation predicts, whatever the pulse's shape. Needs the run's
// PREFIX.line.dump and PREFIX.velocity.csv (wave-velocity: its V_S,P-P, else dL/dt, bounds the
// window before the reflection). Writes PREFIX.phase.csv (f_Hz, V_phase_m_per_s, q_per_m, spheres,
// R2, status, detail) and prints the result; exit 3 when there is no answer.
#include <cmath>
#include <cstdio>
#include <string>

#include "common/tool.h"
#include "wave/run_phase.h"

int main(int argc, char **argv) {
  CLI::App app{"wave-phase: phase velocity of a wave run at one frequency, from its line traces"};
  app.name("wave-phase");
  std::string run;
  double f = -1;
  app.add_option("--run", run, "prefix of the wave run (PREFIX.wave.txt, .line.dump, .velocity.csv)")
      ->required();
  app.add_option("--f", f, "frequency [Hz] (default: the pulse's)")->check(CLI::Range(1.0, 1e9));
  return tool::run(app, argc, argv, [&] {
    const wave::RunInfo info = wave::read_info(run);
    const double freq = f > 0 ? f : info.f;
    const wave::PhaseVelocity p = wave::run_phase_velocity(info, freq);
    FILE *out = std::fopen((run + ".phase.csv").c_str(), "w");
    if (!out) throw std::runtime_error("cannot write " + run + ".phase.csv");
    std::fprintf(out, "f_Hz,V_phase_m_per_s,q_per_m,spheres,R2,status,detail\n");
    if (p.why.empty()) {
      std::fprintf(out, "%.9g,%.9g,%.9g,%d,%.6f,ok,\n", freq, p.V, p.q, p.spheres, p.r2);
      std::printf("wave-phase: %s: phase velocity at %.6g Hz: %.6g m/s (%d spheres, R^2 %.6f)\n",
                  run.c_str(), freq, p.V, p.spheres, p.r2);
    } else {
      std::fprintf(out, "%.9g,,,%d,,no answer,%s\n", freq, p.spheres, p.why.c_str());
      std::printf("wave-phase: %s: no phase velocity at %.6g Hz: %s\n", run.c_str(), freq,
                  p.why.c_str());
    }
    std::fclose(out);
    return p.why.empty() ? 0 : 3;
  });
}
