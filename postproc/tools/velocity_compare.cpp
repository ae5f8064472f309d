// velocity-compare: V_S,P-P and V_S,dL/dt of a wave run (RUN.velocity.csv, wave-velocity) against a
// reference run, usually the layer chain of the same lattice and pulse (lattice-chain, which also
// records the long-wave value), within a relative tolerance; optionally P-P against dL/dt of the
// run (paper: "within 3 %"), and the change between two runs against the change between their
// references (e.g. doubling G_p in a study file). Exit 0 within every tolerance, 1 outside or
// without an answer.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/csv_reader.h"
#include "common/keyvalue.h"
#include "common/tool.h"
#include "wave/velocity_record.h"

using wave::velocity_of;

int main(int argc, char **argv) {
  CLI::App app{
      "velocity-compare: V_S of a wave run against a reference run (exit 1 outside the tolerance)"};
  app.name("velocity-compare");
  std::string run, reference, scaled_run, scaled_reference, row;
  double tolerance = 0.005, self = -1, scaled_tolerance = 0.002, min_change = 0,
         long_wave_tolerance = -1;
  app.add_option("--run", run, "prefix of the wave run")->required();
  app.add_option("--reference", reference, "prefix of the reference run (e.g. lattice-chain --out)")
      ->required();
  app.add_option("--tolerance", tolerance, "relative difference allowed per method")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--self", self,
                 "also hold P-P against dL/dt of the run within this relative difference")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--scaled-run", scaled_run,
                 "a second run: V(scaled run)/V(run) is held against ...");
  app.add_option("--scaled-reference", scaled_reference, "... V(scaled reference)/V(reference)");
  app.add_option("--scaled-tolerance", scaled_tolerance,
                 "relative difference allowed of the two ratios")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--scaled-min-change", min_change,
                 "the references' ratio must differ from 1 by at least this (the test can fail)")
      ->check(CLI::Range(0.0, 10.0));
  app.add_option("--long-wave", long_wave_tolerance,
                 "also hold dL/dt of the run against the reference's long-wave V_S (lattice-chain)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--row", row,
                 "print one table row (LABEL | P-P (reference) diff | dL/dt (reference) diff | "
                 "long-wave) instead");
  return tool::run(app, argc, argv, [&] {
    bool ok = true;
    std::string cells;
    for (const char *method : {"p-p", "dl-dt"}) {
      const double a = velocity_of(run, method), b = velocity_of(reference, method);
      const double d = a / b - 1;
      const bool good = std::isfinite(d) && std::fabs(d) <= tolerance;
      ok = ok && good;
      char text[200];
      if (row.empty()) {
        std::snprintf(
            text, sizeof text,
            "%s: run %.4f m/s, reference %.4f m/s, difference %+.4f %% (tolerance %.2f %%)%s\n",
            method, a, b, 100 * d, 100 * tolerance, good ? "" : "  OUTSIDE");
        std::fputs(text, stdout);
      } else {
        std::snprintf(text, sizeof text, "%8.2f (%8.2f) %+6.3f%% | ", a, b, 100 * d);
        cells += text;
      }
    }
    if (self >= 0) {
      const double d = velocity_of(run, "p-p") / velocity_of(run, "dl-dt") - 1;
      const bool good = std::isfinite(d) && std::fabs(d) <= self;
      ok = ok && good;
      std::printf("P-P against dL/dt of the run: %+.3f %% (tolerance %.1f %%)%s\n", 100 * d,
                  100 * self, good ? "" : "  OUTSIDE");
    }
    if (long_wave_tolerance >= 0) {
      const keyvalue::File info(reference + ".wave.txt");
      const double V = info.number("long_wave_V_S"), d = velocity_of(run, "dl-dt") / V - 1;
      const bool good = std::isfinite(d) && std::fabs(d) <= long_wave_tolerance;
      ok = ok && good;
      std::printf("dL/dt against the long-wave V_S %.4f m/s: %+.3f %% (tolerance %.1f %%)%s\n", V,
                  100 * d, 100 * long_wave_tolerance, good ? "" : "  OUTSIDE");
    }
    if (!scaled_run.empty() || !scaled_reference.empty()) {
      if (scaled_run.empty() || scaled_reference.empty())
        throw tool::UsageError("--scaled-run and --scaled-reference go together");
      for (const char *method : {"p-p", "dl-dt"}) {
        const double r_run = velocity_of(scaled_run, method) / velocity_of(run, method);
        const double r_ref = velocity_of(scaled_reference, method) / velocity_of(reference, method);
        const double d = r_run / r_ref - 1;
        const bool good = std::isfinite(d) && std::fabs(d) <= scaled_tolerance &&
                          std::fabs(r_ref - 1) >= min_change;
        ok = ok && good;
        std::printf(
            "%s: V changes by x %.6f in the runs, x %.6f in the references: %+.4f %% (tolerance "
            "%.2f %%)%s\n",
            method, r_run, r_ref, 100 * d, 100 * scaled_tolerance, good ? "" : "  OUTSIDE");
      }
    }
    if (!row.empty()) {
      const keyvalue::File info(reference + ".wave.txt");
      const double long_wave = info.has("long_wave_V_S") ? info.number("long_wave_V_S") : NAN;
      std::printf("%s | %s%8.2f  %s\n", row.c_str(), cells.c_str(), long_wave, ok ? "ok" : "OFF");
    }
    return ok ? 0 : 1;
  });
}
