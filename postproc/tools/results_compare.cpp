// results-compare: two studies of the same scene side by side (e.g. the Cavarretta law against the
// paper's, bench/compare_laws.sh). Reads each study's g0.csv (g0-table) and g0.fits.csv, joins the
// rows of the same packing, S_q and sigma', and prints V_S,P-P, V_S,dL/dt and G0 of both with the
// ratio B / A, then the fitted exponent n of G0 ~ sigma'^n per packing and S_q. Writes OUT.csv.
// A row that only one study has is listed as such, not dropped silently.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/csv_reader.h"
#include "common/tool.h"
#include "study/results_rows.h"

using study::row_of;

int main(int argc, char **argv) {
  CLI::App app{"results-compare: V_S, G0 and n of two studies of the same scene, B against A"};
  app.name("results-compare");
  std::string a_dir, b_dir, a_label = "A", b_label = "B", out;
  app.add_option("--a", a_dir, "study folder A (with g0.csv and g0.fits.csv)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--b", b_dir, "study folder B")->required()->check(CLI::ExistingDirectory);
  app.add_option("--a-label", a_label, "name of A in the table");
  app.add_option("--b-label", b_label, "name of B in the table");
  app.add_option("--out", out, "prefix of the CSV written (OUT.csv)")->required();
  return tool::run(app, argc, argv, [&] {
    const csv::Table a(a_dir + "/g0.csv"), b(b_dir + "/g0.csv");
    const csv::Table fa(a_dir + "/g0.fits.csv"), fb(b_dir + "/g0.fits.csv");
    FILE *f = std::fopen((out + ".csv").c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + out + ".csv");
    std::fprintf(f, "packing,S_q,sigma,V_pp_a,V_pp_b,V_pp_ratio,V_dl_a,V_dl_b,V_dl_ratio,G0_a_MPa,"
                    "G0_b_MPa,G0_ratio\n");
    std::printf("%-6s %-8s %-8s | %-10s %-10s %-7s | %-10s %-10s %-7s  (A = %s, B = %s)\n",
                "packing", "S_q [m]", "sigma'", "V_pp A", "V_pp B", "B/A", "G0 A", "G0 B", "B/A",
                a_label.c_str(), b_label.c_str());
    int missing = 0;
    for (std::size_t i = 0; i < a.rows(); ++i) {
      const std::string packing = a.text(i, "packing");
      const double S_q = a.number(i, "S_q"), sigma = a.number(i, "sigma");
      const long j = row_of(b, packing, S_q, &sigma);
      if (j < 0) {
        std::printf("%-6s %-8g %-8g | only in %s\n", packing.c_str(), S_q, sigma, a_label.c_str());
        ++missing;
        continue;
      }
      const auto J = static_cast<std::size_t>(j);
      const double pa = a.number_or_nan(i, "V_pp"), pb = b.number_or_nan(J, "V_pp");
      const double da = a.number_or_nan(i, "V_dl"), db = b.number_or_nan(J, "V_dl");
      const double ga = a.number_or_nan(i, "G0_MPa"), gb = b.number_or_nan(J, "G0_MPa");
      std::fprintf(f, "%s,%.6g,%.6g,%.9g,%.9g,%.6f,%.9g,%.9g,%.6f,%.6g,%.6g,%.6f\n",
                   packing.c_str(), S_q, sigma, pa, pb, pb / pa, da, db, db / da, ga, gb, gb / ga);
      std::printf("%-6s %-8g %-8g | %-10.3f %-10.3f %-7.4f | %-10.2f %-10.2f %-7.4f\n",
                  packing.c_str(), S_q, sigma, pa, pb, pb / pa, ga, gb, gb / ga);
    }
    for (std::size_t j = 0; j < b.rows(); ++j) {
      const double sigma = b.number(j, "sigma");
      if (row_of(a, b.text(j, "packing"), b.number(j, "S_q"), &sigma) < 0) {
        std::printf("%-6s %-8g %-8g | only in %s\n", b.text(j, "packing").c_str(),
                    b.number(j, "S_q"), sigma, b_label.c_str());
        ++missing;
      }
    }
    std::fclose(f);
    std::printf("exponent n of G0 ~ sigma'^n (g0.fits.csv):\n");
    for (std::size_t i = 0; i < fa.rows(); ++i) {
      const std::string packing = fa.text(i, "packing");
      const double S_q = fa.number(i, "S_q");
      const long j = row_of(fb, packing, S_q, nullptr);
      std::printf("  %-6s S_q %-8g n %s %s", packing.c_str(), S_q, a_label.c_str(),
                  fa.text(i, "n_fit").c_str());
      if (j >= 0)
        std::printf(", %s %s\n", b_label.c_str(), fb.text(static_cast<std::size_t>(j), "n_fit").c_str());
      else
        std::printf(" (not in %s)\n", b_label.c_str());
    }
    return missing ? 1 : 0;
  });
}
