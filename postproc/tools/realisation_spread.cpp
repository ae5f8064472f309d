// realisation-spread: how far V_S differs between realisations (seeds) of one random state (benchmark
// support, not a test). Each input is a study's results.csv (the row of --packing, --S_q, --sigma) or
// a wave's PREFIX.velocity.csv (one realisation each). Prints, per method (P-P, dL/dt, xcorr), every
// value, the mean, the sample standard deviation s between realisations and the standard error
// s / sqrt(k) of the mean, the last two also relative to the mean in per cent. A preparation change
// makes another realisation, so a V_S that moves by less than s has not moved measurably.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/csv_reader.h"
#include "common/strict.h"
#include "common/tool.h"
#include "study/results_rows.h"

namespace {

struct Realisation {
  std::string file;
  double pp = NAN, dl = NAN, xc = NAN;
};

bool ends_with(const std::string &s, const std::string &tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

double number_of(const std::string &text, const std::string &what) {
  double v = 0;
  if (!strict::parse_double(text, v))
    throw tool::UsageError(what + " '" + strict::printable(text) + "' is not a number");
  return v;
}

Realisation from_velocity(const std::string &path) {
  const csv::Table t(path);
  Realisation r{path};
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (t.text(i, "status") != "ok") continue;
    const std::string m = t.text(i, "method");
    if (m == "p-p") r.pp = t.number(i, "V_m_per_s");
    if (m == "dl-dt") r.dl = t.number(i, "V_m_per_s");
    if (m == "xcorr") r.xc = t.number(i, "V_m_per_s");
  }
  return r;
}

Realisation from_results(const std::string &path, const std::string &packing, double S_q,
                         double sigma) {
  const csv::Table t(path);
  const long row = study::row_of(t, packing, S_q, &sigma);
  if (row >= 0) {
    const auto i = static_cast<std::size_t>(row);
    return {path, t.number_or_nan(i, "V_pp"), t.number_or_nan(i, "V_dl"),
            t.number_or_nan(i, "V_xc")};
  }
  throw csv::FormatError(path + ": no row with packing " + packing + ", S_q " +
                         strict::printable(std::to_string(S_q)) + ", sigma " +
                         std::to_string(sigma));
}

void print_method(const char *name, const std::vector<Realisation> &all,
                  double Realisation::*field) {
  std::vector<double> v;
  for (const Realisation &r : all)
    if (!std::isnan(r.*field)) v.push_back(r.*field);
  std::printf("%-6s", name);
  for (double x : v) std::printf(" %10.3f", x);
  if (v.size() < 2) {
    std::printf("   (fewer than two realisations: no spread)\n");
    return;
  }
  double mean = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double s = std::sqrt(ss / static_cast<double>(v.size() - 1));
  const double se = s / std::sqrt(static_cast<double>(v.size()));
  std::printf("   mean %.3f m/s, s %.3f m/s (%.3f %%), standard error %.3f m/s (%.3f %%), k = %zu\n",
              mean, s, 100 * s / mean, se, 100 * se / mean, v.size());
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{"realisation-spread: V_S of one random state over several realisations (seeds)"};
  app.name("realisation-spread");
  std::vector<std::string> files;
  std::string packing, S_q_text = "0", sigma_text = "1e5";
  app.add_option("files", files, "results.csv of studies or PREFIX.velocity.csv of waves")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--packing", packing, "rdp or rlp (for results.csv)");
  app.add_option("--S_q", S_q_text, "RMS roughness [m] (for results.csv)");
  app.add_option("--sigma", sigma_text, "isotropic stress [Pa] (for results.csv)");
  return tool::run(app, argc, argv, [&] {
    const double S_q = number_of(S_q_text, "--S_q"), sigma = number_of(sigma_text, "--sigma");
    std::vector<Realisation> all;
    for (const std::string &f : files) {
      if (ends_with(f, ".velocity.csv")) {
        all.push_back(from_velocity(f));
      } else {
        if (packing.empty()) throw tool::UsageError("--packing is needed to read " + f);
        all.push_back(from_results(f, packing, S_q, sigma));
      }
    }
    std::printf("V_S [m/s] of %zu realisation(s):\n", all.size());
    for (const Realisation &r : all) std::printf("  %s\n", r.file.c_str());
    print_method("P-P", all, &Realisation::pp);
    print_method("dL/dt", all, &Realisation::dl);
    print_method("xcorr", all, &Realisation::xc);
    return 0;
  });
}
