// grading-curve: the grading curve of a saved state's spheres (their radii in PREFIX.atoms.dump,
// percent passing by mass) against the study's particles.gradation (packing/gradation.h): the
// largest difference in percent passing, as a laboratory would quote it, and the state's Sauter
// mean d32 against the planned one (the study's D). Exit 0 ok, 1 outside --max-difference, 2 bad
// input.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/tool.h"
#include "packing/gradation.h"
#include "packing/state_files.h"
#include "study/study_file.h"

int main(int argc, char **argv) {
  CLI::App app{"grading-curve: a saved state's grading curve against its study's particles.gradation"};
  app.name("grading-curve");
  std::string prefix, study_path, csv;
  double max_difference = -1, d32_tolerance = -1;
  app.add_option("--state", prefix, "prefix of the saved state")->required();
  app.add_option("--study", study_path, "the study file with particles.gradation")->required();
  app.add_option("--csv", csv, "write each sieve's asked and realised percent passing");
  app.add_option("--max-difference", max_difference,
                 "fail when the largest difference in percent passing exceeds this [%]")
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--d32-tolerance", d32_tolerance,
                 "fail when the state's d32 differs from the planned one by more than this (relative)")
      ->check(CLI::Range(0.0, 1.0));
  return tool::run(app, argc, argv, [&] {
    const study::Study s = study::read_study(study_path);
    if (!s.graded()) throw tool::UsageError(study_path + " has no particles.gradation");
    const packing::SavedState st = packing::read_saved_state(prefix);
    std::vector<double> d;
    double sum3 = 0, sum2 = 0;
    for (const auto &p : st.particles) {
      d.push_back(2 * p.radius);
      sum3 += std::pow(2 * p.radius, 3);
      sum2 += std::pow(2 * p.radius, 2);
    }
    const double worst = packing::largest_passing_difference(s.gradation, d);
    const double d32 = sum3 / sum2, planned = s.material.D;
    std::printf(
        "grading-curve: %s: %zu spheres in %zu size classes; largest difference in percent passing "
        "%.3f %% (the classes alone: at most %.3g %%); d32 %.6g m against the planned %.6g m "
        "(%+.3f %%)\n",
        prefix.c_str(), d.size(), s.size_classes.size(), worst, s.gradation_accuracy, d32, planned,
        100 * (d32 / planned - 1));
    if (!csv.empty()) {
      FILE *f = std::fopen(csv.c_str(), "w");
      if (!f) throw std::runtime_error("cannot write " + csv);
      std::fprintf(f, "sieve_m,passing_asked,passing_realised\n");
      for (const auto &sv : s.gradation) {
        double below = 0, total = 0;
        for (double x : d) {
          total += x * x * x;
          if (x <= sv.d) below += x * x * x;
        }
        std::fprintf(f, "%.10g,%.6g,%.6g\n", sv.d, sv.passing, 100 * below / total);
      }
      std::fclose(f);
    }
    bool ok = true;
    if (max_difference >= 0 && worst > max_difference) {
      std::printf("grading-curve: %.3f %% is above --max-difference %.3g %%\n", worst, max_difference);
      ok = false;
    }
    if (d32_tolerance >= 0 && std::fabs(d32 / planned - 1) > d32_tolerance) {
      std::printf("grading-curve: d32 is outside --d32-tolerance %.3g\n", d32_tolerance);
      ok = false;
    }
    return ok ? 0 : 1;
  });
}
