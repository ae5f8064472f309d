// wave-plan: what a wave run through a saved state needs (scripts/wave.sh passes it to decks/wave.liggghts):
// the wall heights, the line of spheres in z from the transmitter (Fig. 5) and the simulated time, from an
// arrival estimated with the state's contact stiffness (analytic V_S of wave/analytic.h; the DEM wave of a
// random packing is slower, so its estimate is halved) instead of simulating dead time. Prints shell
// assignments (key=value).
#include <cmath>
#include <cstdio>
#include <string>

#include "common/cli.h"
#include "common/csv_reader.h"
#include "common/dump_reader.h"
#include "common/keyvalue.h"
#include "wave/analytic.h"
#include "wave/plan.h"
#include "wave/pulse.h"

namespace {

const char *usage =
    "usage: wave-plan --state PREFIX --packing fcc|random --sigma PA [--S_q M] [--direction x|z] [--f HZ]\n"
    "                 [--pulse cosine|hann] [--cycles N]\n"
    "  Reads PREFIX.walls.txt, .summary.csv and .atoms.dump of a saved state and prints z_bottom, z_top,\n"
    "  line_x, line_y, line_radius, V_estimate, t_end as shell assignments.\n";

int run(const cli::Args &a) {
  const std::string state = a.text("state"), packing = a.text("packing");
  if (packing != "fcc" && packing != "random") throw cli::UsageError("--packing must be fcc or random, got '" + packing + "'");
  wave::Material m;
  m.S_q = a.number("S_q", 0.0, 0.0, 1e-3);
  const double sigma = a.required("sigma", 1e-3, 1e12);
  wave::Pulse p;
  p.shape = a.text("pulse", "cosine");
  p.f = a.number("f", 2e4, 1, 1e9);
  p.cycles = static_cast<int>(a.number("cycles", 3, 1, 100));
  p.check();
  const std::string direction = a.text("direction", "x");
  if (direction != "x" && direction != "z") throw cli::UsageError("--direction must be x or z, got '" + direction + "'");

  const keyvalue::File walls(state + ".walls.txt");
  const double z_bottom = walls.number("z_bottom"), z_top = walls.number("z_top");
  const csv::Table summary(state + ".summary.csv");
  const double e = summary.number(0, "void_ratio"), C_N = summary.number(0, "C_N");
  const auto frames = dump::read(state + ".atoms.dump");
  const dump::Frame &f = frames.back();
  const int cx = f.column("x"), cy = f.column("y"), cz = f.column("z");
  // the line: through the sphere of the lowest layer (within D/2 of the lowest centre) nearest the box axis
  const double xm = 0.5 * (f.box[0][0] + f.box[0][1]), ym = 0.5 * (f.box[1][0] + f.box[1][1]);
  double z_low = HUGE_VAL;
  for (const auto &r : f.atoms) z_low = std::fmin(z_low, r[cz]);
  double best = HUGE_VAL, line_x = xm, line_y = ym;
  for (const auto &r : f.atoms) {
    if (r[cz] > z_low + 0.5 * m.D) continue;
    const double d2 = (r[cx] - xm) * (r[cx] - xm) + (r[cy] - ym) * (r[cy] - ym);
    if (d2 < best) {
      best = d2;
      line_x = r[cx];
      line_y = r[cy];
    }
  }
  double V;
  if (packing == "fcc") {
    const double n_xy = std::round((f.box[0][1] - f.box[0][0]) / m.D);  // spheres per row (d_xy is within 0.1 % of D)
    const int layers = static_cast<int>(std::lround(f.atoms.size() / (n_xy * n_xy)));
    const wave::LongWave lw = wave::fcc_long_wave(wave::fcc_chain(m, sigma, layers));
    V = direction == "x" ? lw.V_S : lw.V_P;
  } else {
    const wave::RandomAnalytic ra = wave::random_isotropic(m, sigma, e, C_N);
    V = direction == "x" ? ra.V_S : ra.V_P;
  }
  const double H = z_top - z_bottom;
  const double t_end = wave::simulated_time(p.duration(), H, wave::lower_speed_bound(V, packing == "fcc"));
  std::printf("z_bottom=%.17g\nz_top=%.17g\nline_x=%.17g\nline_y=%.17g\nline_radius=%.17g\nV_estimate=%.6g\nt_end=%.6g\n", z_bottom, z_top, line_x,
              line_y, 0.5 * m.D, V, t_end);
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  return cli::run_tool(argc, argv, "wave-plan", usage, {"state", "packing", "sigma", "S_q", "direction", "f", "pulse", "cycles"}, {}, run);
}
