// roughness-types: the roughness of a saved state's spheres as LIGGGHTS holds it (the atom type of
// each sphere in PREFIX.atoms.dump, the S_q of each type from PREFIX.manifest.toml), against the
// distribution the study asked for (particles.roughness_cv; docs/roughness_distribution.md).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/tool.h"
#include "packing/state_files.h"
#include "study/material_source.h"

int main(int argc, char **argv) {
  CLI::App app{
      "roughness-types: realised S_q of a saved state's spheres (their atom types) against the "
      "study's\n"
      "log-normal distribution. Exit 0 ok, 1 outside --tolerance, 2 bad input."};
  app.name("roughness-types");
  std::string prefix, csv;
  double tolerance = -1;
  app.add_option("--state", prefix, "prefix of the saved state")->required();
  app.add_option("--csv", csv, "write the figures as CSV (named columns)");
  app.add_option("--tolerance", tolerance,
                 "fail when the realised mean or coefficient of variation differs from the "
                 "distribution's by more than this (relative)")
      ->check(CLI::Range(0.0, 10.0));
  return tool::run(app, argc, argv, [&] {
    const rough::Material m = study::material_of_state(prefix);
    const rough::RoughnessTypes types = m.roughness_types();
    const int n = static_cast<int>(types.S_q.size());
    const packing::SavedState st = packing::read_saved_state(prefix);
    std::vector<long> count(n, 0);
    double sum = 0.0, sum2 = 0.0;
    for (const auto &p : st.particles) {
      if (p.type < 1 || p.type > n)
        throw std::runtime_error(prefix + ".atoms.dump: sphere " + std::to_string(p.id) +
                                 " has type " + std::to_string(p.type) + ", but the manifest gives " +
                                 std::to_string(n) + " roughness type(s)");
      ++count[p.type - 1];
      const double S = types.S_q[p.type - 1];
      sum += S, sum2 += S * S;
    }
    const double N = static_cast<double>(st.particles.size());
    const double mean = sum / N, sd = std::sqrt(std::fmax(0.0, sum2 / N - mean * mean));
    const double cv = mean > 0 ? sd / mean : 0.0;
    long fewest = count[0], most = count[0];
    for (long c : count) fewest = std::min(fewest, c), most = std::max(most, c);
    const double mean_error = m.S_q > 0 ? mean / m.S_q - 1.0 : 0.0;
    const double cv_error = m.roughness_cv > 0 ? cv / m.roughness_cv - 1.0 : cv;
    std::printf(
        "%s: %.0f spheres of %d roughness type(s) (%ld-%ld each); S_q mean %.4g m (distribution "
        "%.4g m, %+.2f %%), coefficient of variation %.4f (distribution %.4f, %+.2f %%); the types "
        "alone: mean %.4g m, sd %.4g m\n",
        prefix.c_str(), N, n, fewest, most, mean, m.S_q, 100 * mean_error, cv, m.roughness_cv,
        100 * cv_error, types.mean, types.sd);
    if (!csv.empty()) {
      FILE *f = std::fopen(csv.c_str(), "w");
      if (!f) throw std::runtime_error("cannot write " + csv);
      std::fprintf(f,
                   "state,spheres,types,fewest_per_type,most_per_type,S_q_mean,S_q_cv,"
                   "distribution_mean,distribution_cv,mean_error,cv_error\n"
                   "%s,%.0f,%d,%ld,%ld,%.9g,%.9g,%.9g,%.9g,%.6g,%.6g\n",
                   prefix.c_str(), N, n, fewest, most, mean, cv, m.S_q, m.roughness_cv,
                   mean_error, cv_error);
      std::fclose(f);
    }
    if (tolerance >= 0 && (std::fabs(mean_error) > tolerance || std::fabs(cv_error) > tolerance)) {
      std::printf("  FAIL: outside the tolerance %.3g\n", tolerance);
      return 1;
    }
    return 0;
  });
}
