// fit-compare: how far smaller samples of a study are from its paper-scale run (issue 13's paper-fit
// preset: "within 1 % of the paper-scale run for every packing, S_q and stress, over several seeds for
// random packings; report the worst case"). Reads the reference results.csv (a paper-scale run or its
// records) and the results.csv of each trial study (one per seed), joins the rows of the same packing,
// S_q and sigma', and gives per row and method (V_S,P-P, V_S,dL/dt) the relative difference of every
// trial, their mean and the worst (largest in size); then the worst per packing and overall, and
// whether it is within --limit. A row a trial lacks, or a velocity without an answer, is counted and
// named, never taken for agreement. Writes OUT.csv (one row per state and method).
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "common/csv_reader.h"
#include "common/tool.h"
#include "study/results_rows.h"

namespace {

struct Worst {
  double difference = 0;  // signed, the largest in size
  std::string where;
};

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "fit-compare: V_S of trial studies (smaller samples, one per seed) against a reference "
      "study's results.csv,\nper state and method: each trial's relative difference, their mean "
      "and the worst; the worst per packing and overall against --limit"};
  app.name("fit-compare");
  std::string reference, out;
  std::vector<std::string> trials;
  double limit = 0.01;
  app.add_option("--reference", reference, "results.csv of the reference (paper-scale) run")
      ->required();
  app.add_option("--trials", trials, "results.csv of each trial study")->required();
  app.add_option("--limit", limit, "relative difference allowed")->check(CLI::Range(1e-6, 1.0));
  app.add_option("--out", out, "prefix of the CSV written (OUT.csv)")->required();
  return tool::run(app, argc, argv, [&] {
    const csv::Table ref(reference);
    std::vector<csv::Table> runs;
    for (const auto &t : trials) runs.emplace_back(t);
    FILE *f = std::fopen((out + ".csv").c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + out + ".csv");
    std::fprintf(f, "packing,S_q,sigma,method,reference,trials,answers,mean_difference,"
                    "worst_difference\n");
    std::map<std::string, Worst> per_packing;
    Worst overall;
    int unanswered = 0;
    for (std::size_t i = 0; i < ref.rows(); ++i) {
      const std::string packing = ref.text(i, "packing");
      const double S_q = ref.number(i, "S_q"), sigma = ref.number(i, "sigma");
      for (const char *method : {"V_pp", "V_dl"}) {
        const double v_ref = ref.number_or_nan(i, method);
        const std::string where = packing + " S_q " + ref.text(i, "S_q") + " sigma' " +
                                  ref.text(i, "sigma") + " " + method;
        if (std::isnan(v_ref)) {
          std::printf("%s: no reference value\n", where.c_str());
          ++unanswered;
          continue;
        }
        double sum = 0;
        int answers = 0;
        Worst row;
        for (std::size_t k = 0; k < runs.size(); ++k) {
          const long j = study::row_of(runs[k], packing, S_q, &sigma);
          const double v = j < 0 ? NAN : runs[k].number_or_nan(static_cast<std::size_t>(j), method);
          if (std::isnan(v)) {
            std::printf("%s: no answer in %s\n", where.c_str(), trials[k].c_str());
            ++unanswered;
            continue;
          }
          const double d = v / v_ref - 1;
          sum += d;
          if (++answers == 1 || std::fabs(d) > std::fabs(row.difference))
            row = {d, where + " (" + trials[k] + ")"};
        }
        const double mean = answers ? sum / answers : NAN;
        std::fprintf(f, "%s,%s,%s,%s,%.9g,%zu,%d,%.6g,%.6g\n", packing.c_str(),
                     ref.text(i, "S_q").c_str(), ref.text(i, "sigma").c_str(), method, v_ref,
                     runs.size(), answers, mean, answers ? row.difference : NAN);
        if (!answers) continue;
        Worst &p = per_packing[packing];
        if (p.where.empty() || std::fabs(row.difference) > std::fabs(p.difference)) p = row;
        if (overall.where.empty() || std::fabs(row.difference) > std::fabs(overall.difference))
          overall = row;
      }
    }
    std::fclose(f);
    for (const auto &[packing, w] : per_packing)
      std::printf("%-4s worst %+.3f %% (%s)\n", packing.c_str(), 100 * w.difference,
                  w.where.c_str());
    const bool within = std::fabs(overall.difference) <= limit && unanswered == 0;
    std::printf("fit-compare: %zu trials, worst %+.3f %% (%s), %d without an answer: %s the %.3g %% "
                "limit; %s.csv\n",
                runs.size(), 100 * overall.difference, overall.where.c_str(), unanswered,
                within ? "within" : "NOT within", 100 * limit, out.c_str());
    return 0;
  });
}
