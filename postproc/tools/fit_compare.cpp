// fit-compare: how far smaller samples of a study are from its paper-scale run (issue 13's paper-fit
// preset: "within 1 % of the paper-scale run for every packing, S_q and stress, over several seeds for
// random packings; report the worst case"). Reads the reference results.csv (a paper-scale run or its
// records) and the results.csv of each trial study (one per seed), joins the rows of the same packing,
// S_q and sigma', and gives per row and method (V_S,P-P, V_S,dL/dt) the relative difference of every
// trial, their mean and the worst (largest in size); then, per packing and overall, the worst mean
// and the worst single trial, each against --limit. The mean is what a preset is chosen on: the
// reference is itself one realisation, and a small sample's spread between seeds is larger than the
// paper-scale one (docs/paper/fit.md). A row a trial lacks, or a velocity without an answer, is
// counted and named, never taken for agreement; a state the reference has no answer for is named and
// left out (there is nothing to be within). Writes OUT.csv (one row per state and method).
// Several references may be given: a random state's paper-scale V_S is itself one draw of a spread
// (RLP S_q = 0: about 1 % between realisations, docs/paper/fit.md), so the reference of a state is
// then the mean over the realisations that answer it, with their sample standard deviation beside it.
// The first reference (the whole paper-scale run) names the states; the others (realisations of some
// of its paths, other seeds) join the states they have.
// Beside each mean its standard error: the trials' sample standard deviation over sqrt(answers),
// combined in quadrature with the reference mean's (its spread over sqrt(realisations)), the two
// being independent draws. A mean beyond the limit by less than about two standard errors is not
// resolved by the seeds run: more seeds, not a bigger sample, decide it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/csv_reader.h"
#include "common/format.h"
#include "common/tool.h"
#include "study/results_rows.h"

namespace {

struct Worst {
  double difference = 0;  // signed, the largest in size
  std::string where;
  void offer(double d, const std::string &w) {
    if (where.empty() || std::fabs(d) > std::fabs(difference)) *this = {d, w};
  }
};

struct Worsts {
  Worst mean, trial;
};

// one state's reference: the mean of the realisations that answer it and their spread
struct Reference {
  double value = NAN, spread = NAN;  // spread: sample standard deviation / mean (NaN below two)
  int realisations = 0;
  double low = NAN, high = NAN;
};

Reference reference_of(const std::vector<csv::Table> &refs, const std::string &packing, double S_q,
                       double sigma, const char *method) {
  Reference r;
  double sum = 0, sum_sq = 0;
  for (const auto &t : refs) {
    const long j = study::row_of(t, packing, S_q, &sigma);
    const double v = j < 0 ? NAN : t.number_or_nan(static_cast<std::size_t>(j), method);
    if (std::isnan(v)) continue;
    sum += v;
    sum_sq += v * v;
    ++r.realisations;
    r.low = r.realisations == 1 ? v : std::fmin(r.low, v);
    r.high = r.realisations == 1 ? v : std::fmax(r.high, v);
  }
  if (!r.realisations) return r;
  r.value = sum / r.realisations;
  if (r.realisations > 1) {
    const double var = (sum_sq - r.realisations * r.value * r.value) / (r.realisations - 1);
    r.spread = std::sqrt(std::fmax(var, 0.0)) / r.value;
  }
  return r;
}

// the same file given twice would count one realisation twice, or hold a run against itself
void refuse_repeats(const std::vector<std::string> &files) {
  namespace fs = std::filesystem;
  std::map<fs::path, std::string> seen;
  for (const auto &f : files) {
    const fs::path c = fs::weakly_canonical(f);
    const auto [it, fresh] = seen.emplace(c, f);
    if (!fresh)
      throw tool::UsageError(f + " is given twice (as " + it->second + " and " + f +
                             ") among --reference and --trials");
  }
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "fit-compare: V_S of trial studies (smaller samples, one per seed) against a reference "
      "study's results.csv,\nper state and method: each trial's relative difference, their mean "
      "and the worst; the worst per packing and overall against --limit"};
  app.name("fit-compare");
  std::string out;
  std::vector<std::string> references, trials;
  double limit = 0.01;
  app.add_option("--reference", references,
                 "results.csv of the reference (paper-scale) run, then of further paper-scale "
                 "realisations (other seeds) whose mean is the reference of the states they share")
      ->required();
  app.add_option("--trials", trials, "results.csv of each trial study")->required();
  app.add_option("--limit", limit, "relative difference allowed")->check(CLI::Range(1e-6, 1.0));
  std::vector<std::string> packings;
  app.add_option("--packings", packings,
                 "compare only these packings' states (a candidate run of some packings only); "
                 "default: every state of the first reference")
      ->check(CLI::IsMember({"fcc", "rdp", "rlp"}));
  app.add_option("--out", out, "prefix of the CSV written (OUT.csv)")->required();
  return tool::run(app, argc, argv, [&] {
    std::vector<std::string> all = references;
    all.insert(all.end(), trials.begin(), trials.end());
    refuse_repeats(all);
    std::vector<csv::Table> refs;
    for (const auto &r : references) refs.emplace_back(r);
    const csv::Table &ref = refs.front();
    std::vector<csv::Table> runs;
    for (const auto &t : trials) runs.emplace_back(t);
    FILE *f = std::fopen((out + ".csv").c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + out + ".csv");
    std::fprintf(f, "packing,S_q,sigma,method,reference,trials,answers,mean_difference,"
                    "worst_difference,references,reference_spread,trial_spread,standard_error\n");
    std::map<std::string, Worsts> per_packing;
    Worsts overall;
    int unanswered = 0, unreferenced = 0, averaged = 0;
    // means beyond the limit, with their standard errors: resolved when the miss exceeds two of them
    std::vector<std::string> resolved, unresolved;
    int other_packings = 0;
    for (std::size_t i = 0; i < ref.rows(); ++i) {
      const std::string packing = ref.text(i, "packing");
      if (!packings.empty() &&
          std::find(packings.begin(), packings.end(), packing) == packings.end()) {
        ++other_packings;
        continue;
      }
      const double S_q = ref.number(i, "S_q"), sigma = ref.number(i, "sigma");
      for (const char *method : {"V_pp", "V_dl"}) {
        const Reference r = reference_of(refs, packing, S_q, sigma, method);
        const double v_ref = r.value;
        const std::string where = packing + " S_q " + ref.text(i, "S_q") + " sigma' " +
                                  ref.text(i, "sigma") + " " + method;
        if (std::isnan(v_ref)) {
          std::printf("%s: no reference value (left out)\n", where.c_str());
          ++unreferenced;
          continue;
        }
        if (r.realisations > 1) {
          std::printf("%s: reference the mean of %d realisations, %.6g m/s (%.6g..%.6g, standard "
                      "deviation %.3f %%)\n",
                      where.c_str(), r.realisations, v_ref, r.low, r.high, 100 * r.spread);
          ++averaged;
        }
        double sum = 0, sum_sq = 0;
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
          sum_sq += d * d;
          ++answers;
          row.offer(d, where + " (" + trials[k] + ")");
        }
        const double mean = answers ? sum / answers : NAN;
        // the spread of the trials' differences (NaN below two answers) and the mean's standard
        // error with the reference's own (a single reference has none that is known)
        const double trial_spread =
            answers > 1
                ? std::sqrt(std::fmax((sum_sq - answers * mean * mean) / (answers - 1), 0.0))
                : NAN;
        const double reference_error =
            r.realisations > 1 ? r.spread / std::sqrt(static_cast<double>(r.realisations)) : 0.0;
        const double standard_error =
            answers > 1 ? std::hypot(trial_spread / std::sqrt(static_cast<double>(answers)),
                                     reference_error)
                        : NAN;
        std::fprintf(f, "%s,%s,%s,%s,%.9g,%zu,%d,%s,%s,%d,%s,%s,%s\n", packing.c_str(),
                     ref.text(i, "S_q").c_str(), ref.text(i, "sigma").c_str(), method, v_ref,
                     runs.size(), answers, format::cell(mean).c_str(),
                     format::cell(answers ? row.difference : NAN).c_str(), r.realisations,
                     format::cell(r.spread).c_str(), format::cell(trial_spread).c_str(),
                     format::cell(standard_error).c_str());
        if (!answers) continue;
        if (std::fabs(mean) > limit) {
          char miss[96];
          if (std::isnan(standard_error))
            std::snprintf(miss, sizeof miss, " %+.3f %% (one answer: no standard error)", 100 * mean);
          else
            std::snprintf(miss, sizeof miss, " %+.3f %% +- %.3f %%", 100 * mean, 100 * standard_error);
          const bool is_resolved = !std::isnan(standard_error) &&
                                   std::fabs(mean) - limit > 2 * standard_error;
          (is_resolved ? resolved : unresolved).push_back(where + miss);
        }
        const std::string of_mean = where + " (mean of " + std::to_string(answers) + ")";
        for (Worsts *w : {&per_packing[packing], &overall}) {
          w->mean.offer(mean, of_mean);
          w->trial.offer(row.difference, row.where);
        }
      }
    }
    std::fclose(f);
    for (const auto &[packing, w] : per_packing)
      std::printf("%-4s worst mean %+.3f %% (%s), worst trial %+.3f %% (%s)\n", packing.c_str(),
                  100 * w.mean.difference, w.mean.where.c_str(), 100 * w.trial.difference,
                  w.trial.where.c_str());
    const auto verdict = [&](const Worst &w) {
      return std::fabs(w.difference) <= limit && unanswered == 0 ? "within" : "NOT within";
    };
    if (other_packings)
      std::printf("fit-compare: %d states of packings not asked for (--packings) left out\n",
                  other_packings);
    if (refs.size() > 1)
      std::printf("fit-compare: %zu reference realisations; %d state-methods referenced to a mean "
                  "of several\n",
                  refs.size(), averaged);
    const auto list = [](const std::vector<std::string> &v) {
      std::string t;
      for (const auto &x : v) t += (t.empty() ? "" : "; ") + x;
      return t.empty() ? std::string("none") : t;
    };
    std::printf("fit-compare: means beyond the %.3g %% limit by more than two standard errors: %s\n",
                100 * limit, list(resolved).c_str());
    std::printf("fit-compare: means beyond it by less (not resolved by these trials): %s\n",
                list(unresolved).c_str());
    std::printf("fit-compare: %zu trials, %d without an answer, %d without a reference value; "
                "worst mean %+.3f %% (%s): %s the %.3g %% limit; worst trial %+.3f %% (%s): %s "
                "it; %s.csv\n",
                runs.size(), unanswered, unreferenced, 100 * overall.mean.difference,
                overall.mean.where.c_str(), verdict(overall.mean), 100 * limit,
                100 * overall.trial.difference, overall.trial.where.c_str(),
                verdict(overall.trial), out.c_str());
    return 0;
  });
}
