// g0-table: G0 = rho_d V_S^2 (rho_d = rho_p / (1 + e)) against sigma' per packing and S_q (paper
// Fig. 8, Tables 1-2), the local exponent n = d ln G0 / d ln sigma' between successive stresses, a
// power-law fit G0 = a sigma'^n per packing and S_q, and the analytical model beside the DEM values
// (wave/analytic.h: FCC layer chain in the long-wave limit; random packings after Yimsiri & Soga
// 2000 with the state's e and C_N). Input: the study's results CSV (scripts/study.sh). Writes
// OUT.csv, OUT.fits.csv, OUT.md, OUT.png.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <filesystem>

#include "common/tool.h"
#include "common/csv_reader.h"
#include "common/format.h"
#include "common/plot.h"
#include "study/material_source.h"
#include "wave/analytic.h"

namespace {

struct Options {
  std::string results, study, out = "g0";
  bool no_plot = false;
};

struct Row {
  std::string packing;
  double S_q = 0, sigma = 0, e = 0, C_N = 0, V_pp = NAN, V_dl = NAN, V_xc = NAN, cutoff = NAN;
  int layers = 0;
  double G0 = NAN, G0_analytic = NAN, V_analytic = NAN, n_local = NAN;
};

using format::cell;

bool same_value(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::fabs(b);
}

// A results table without a row count cannot show a deleted or duplicated row by itself: each
// (packing, S_q, sigma') must be one of the study's waves, once, and with a study every wave must
// be there (study-plan collect writes all of them or none).
void check_rows(const csv::Table &t, const std::vector<Row> &rows, const study::Study *study) {
  const auto where = [&](std::size_t i) {
    return t.path() + ": row " + std::to_string(i + 1) + " (" + rows[i].packing +
           ", S_q = " + rough::Material::number(rows[i].S_q) +
           " m, sigma' = " + rough::Material::number(rows[i].sigma) + " Pa)";
  };
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k)
      if (rows[k].packing == rows[i].packing && same_value(rows[i].S_q, rows[k].S_q) &&
          same_value(rows[i].sigma, rows[k].sigma))
        throw csv::FormatError(where(i) + " repeats row " + std::to_string(k + 1));
    if (!study) continue;
    const auto in = [](const std::vector<double> &v, double x) {
      return std::any_of(v.begin(), v.end(), [&](double y) { return same_value(x, y); });
    };
    if (!study->has_packing(rows[i].packing) || !in(study->roughness, rows[i].S_q) ||
        !in(study->stresses, rows[i].sigma))
      throw csv::FormatError(where(i) + " is not a wave of the study " + study->path +
                             " (samples.packings, particles.roughness, stress.mean)");
    const int layers = rows[i].packing == "fcc" ? study->fcc_layers[2] : 0;
    if (rows[i].layers != layers)
      throw csv::FormatError(where(i) + ", column 'layers' is " + std::to_string(rows[i].layers) +
                             "; the study " + study->path + " has " + std::to_string(layers));
  }
  if (!study) return;
  const std::size_t expected =
      study->packings.size() * study->roughness.size() * study->stresses.size();
  if (rows.size() != expected)
    throw csv::FormatError(t.path() + ": " + std::to_string(rows.size()) + " rows, but the study " +
                           study->path + " has " + std::to_string(expected) +
                           " waves (packings x roughness x stresses); a row is missing");
}

int run(const Options &o) {
  const std::string results = o.results;
  const std::string beside = std::filesystem::path(results).parent_path().string() + "/study.toml";
  const std::string study_path = !o.study.empty()                  ? o.study
                                 : std::filesystem::exists(beside) ? beside
                                                                   : std::string();
  const study::Study study_file =
      study::read_study(study_path.empty() ? study::paper_study() : study_path);
  const csv::Table t(results);
  const std::string out = o.out;
  std::vector<Row> rows;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    Row r;
    r.packing = t.text(i, "packing");
    if (r.packing != "fcc" && r.packing != "rdp" && r.packing != "rlp")
      throw std::runtime_error("row " + std::to_string(i + 1) + ": unknown packing '" + r.packing +
                               "' (fcc, rdp or rlp)");
    r.S_q = t.number(i, "S_q");
    r.sigma = t.number(i, "sigma");
    r.layers = static_cast<int>(t.number(i, "layers"));
    r.e = t.number(i, "void_ratio");
    r.C_N = t.number(i, "C_N");
    r.V_pp = t.number_or_nan(i, "V_pp");
    r.V_dl = t.number_or_nan(i, "V_dl");
    r.V_xc = t.number_or_nan(i, "V_xc");
    r.cutoff = t.number_or_nan(i, "cutoff_Hz");
    const rough::Material m = study_file.material_for(r.S_q);
    r.G0 = wave::bulk_density(m.rho_p, r.e) * r.V_pp * r.V_pp;  // the paper's Fig. 8 uses V_S,P-P
    if (r.packing == "fcc") {
      // the lattice under the study's stress.ratios, polarised as its main wave (isotropic: as before)
      const wave::LongWave lw = wave::fcc_long_wave(
          wave::fcc_chain(m, r.sigma, r.layers, 4, study_file.ratios,
                          study_file.direction() == "y" ? 'y' : 'x'));
      r.V_analytic = lw.V_S;
      r.G0_analytic = wave::bulk_density(m.rho_p, r.e) * lw.V_S * lw.V_S;
    } else {
      const wave::RandomAnalytic ra = wave::random_isotropic(m, r.sigma, r.e, r.C_N);
      r.V_analytic = ra.V_S;
      r.G0_analytic = ra.G;
    }
    rows.push_back(r);
  }
  // Without a study (the paper's material only) the rows cannot be held against its waves.
  check_rows(t, rows, study_path.empty() ? nullptr : &study_file);
  std::sort(rows.begin(), rows.end(), [](const Row &x, const Row &y) {
    return std::tie(x.packing, x.S_q, x.sigma) < std::tie(y.packing, y.S_q, y.sigma);
  });
  // local exponent and fit per packing and roughness
  std::map<std::pair<std::string, double>, std::vector<Row *>> groups;
  for (auto &r : rows) groups[{r.packing, r.S_q}].push_back(&r);
  FILE *fits = std::fopen((out + ".fits.csv").c_str(), "w");
  if (!fits) throw std::runtime_error("cannot write " + out + ".fits.csv");
  std::fprintf(fits, "packing,S_q,points,n_fit,a_fit,n_fit_analytic\n");
  FILE *fits_md = std::fopen((out + ".fits.md").c_str(), "w");
  if (!fits_md) throw std::runtime_error("cannot write " + out + ".fits.md");
  std::fprintf(fits_md,
               "| packing | S_q [m] | points | n (DEM) | n (analytic) |\n|---|---|---|---|---|\n");
  std::map<std::string, std::string> panels;  // packing -> gnuplot plot command
  int style = 1;
  for (auto &g : groups) {
    auto &v = g.second;
    for (std::size_t k = 1; k < v.size(); ++k)
      v[k]->n_local = std::log(v[k]->G0 / v[k - 1]->G0) / std::log(v[k]->sigma / v[k - 1]->sigma);
    // least squares in log-log
    const auto fit = [&](bool analytic, double &n, double &a0) {
      double sx = 0, sy = 0, sxx = 0, sxy = 0;
      int c = 0;
      for (const Row *r : v) {
        const double G = analytic ? r->G0_analytic : r->G0;
        if (!std::isfinite(G)) continue;
        const double x = std::log(r->sigma), y = std::log(G);
        sx += x, sy += y, sxx += x * x, sxy += x * y, ++c;
      }
      if (c < 2) return c;
      n = (sxy - sx * sy / c) / (sxx - sx * sx / c);
      a0 = std::exp((sy - n * sx) / c);
      return c;
    };
    double n = NAN, a0 = NAN, na = NAN, aa = NAN;
    const int c = fit(false, n, a0);
    fit(true, na, aa);
    std::fprintf(fits, "%s,%.6g,%d,%s,%s,%s\n", g.first.first.c_str(), g.first.second, c,
                 cell(n, "%.4f").c_str(), cell(a0).c_str(), cell(na, "%.4f").c_str());
    std::fprintf(fits_md, "| %s | %.6g | %d | %s | %s |\n", g.first.first.c_str(), g.first.second,
                 c, cell(n, "%.4f").c_str(), cell(na, "%.4f").c_str());
    // the figure reads this group's rows from OUT.csv (x: sigma' in kPa, y: G0 and its analytic
    // value in MPa)
    const std::string pick =
        "(strcol(1) eq '" + g.first.first + "' && strcol(2) eq '" + cell(g.first.second) + "' ? $";
    // Fig. 8: a panel per packing, the fitted n of each curve in the legend
    std::string &panel = panels[g.first.first];
    if (panel.empty()) style = 1;
    panel += std::string(panel.empty() ? "plot " : ", ") + plot::quoted(out + ".csv") +
             " using ($3/1e3):" + pick + "11 : NaN) with linespoints lw 2 pt 7 lc " +
             std::to_string(style) + " title 'S_q = " + cell(1e6 * g.first.second) +
             " {/Symbol m}m, DEM (n = " + cell(n, "%.3f") + ")', '' using ($3/1e3):" + pick +
             "12 : NaN) with lines lw 2 dt 2 lc " + std::to_string(style) + " title 'analytic (n = " +
             cell(na, "%.3f") + ")'";
    ++style;
  }
  std::string plots = "set multiplot layout 1," + std::to_string(panels.size()) +
                      " title 'G_0 against confining stress (paper Fig. 8; DEM: V_{S,P-P}; dashed: "
                      "analytical model)'\n";
  for (const auto &[packing, panel] : panels) plots += "set title '" + packing + "'\n" + panel + "\n";
  plots += "unset multiplot";
  std::fclose(fits);
  std::fclose(fits_md);
  FILE *f = std::fopen((out + ".csv").c_str(), "w");
  FILE *md = std::fopen((out + ".md").c_str(), "w");
  if (!f || !md) throw std::runtime_error("cannot write " + out + ".csv");
  std::fprintf(f,
               "packing,S_q,sigma,void_ratio,C_N,V_pp,V_dl,V_xc,spread,V_analytic,G0_MPa,G0_"
               "analytic_MPa,G0_ratio_analytic_over_dem,n_local,cutoff_kHz\n");
  std::fprintf(md,
               "| packing | S_q [um] | sigma' [MPa] | e | C_N | V_S,P-P [m/s] | V_S,dL/dt [m/s] | "
               "V_S,xc [m/s] | spread [%%] | V_S analytic [m/s] | G0 [MPa] | G0 analytic [MPa] | n "
               "(local) | cut-off [kHz] |\n");
  std::fprintf(md, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto &r : rows) {
    std::vector<double> vs;
    for (double x : {r.V_pp, r.V_dl, r.V_xc})
      if (std::isfinite(x)) vs.push_back(x);
    double spread = NAN;
    if (vs.size() >= 2) {
      double mean = 0;
      for (double x : vs) mean += x / vs.size();
      spread = (*std::max_element(vs.begin(), vs.end()) - *std::min_element(vs.begin(), vs.end())) /
               mean;
    }
    std::fprintf(f, "%s,%.6g,%.6g,%.6g,%.6g,%s,%s,%s,%s,%.6g,%s,%.6g,%s,%s,%s\n", r.packing.c_str(),
                 r.S_q, r.sigma, r.e, r.C_N, cell(r.V_pp).c_str(), cell(r.V_dl).c_str(),
                 cell(r.V_xc).c_str(), cell(spread).c_str(), r.V_analytic,
                 cell(1e-6 * r.G0).c_str(), 1e-6 * r.G0_analytic,
                 cell(r.G0_analytic / r.G0).c_str(), cell(r.n_local, "%.4f").c_str(),
                 cell(1e-3 * r.cutoff).c_str());
    std::fprintf(
        md, "| %s | %.2g | %.3g | %.4f | %.3f | %s | %s | %s | %s | %.1f | %s | %.1f | %s | %s |\n",
        r.packing.c_str(), 1e6 * r.S_q, 1e-6 * r.sigma, r.e, r.C_N, cell(r.V_pp, "%.1f").c_str(),
        cell(r.V_dl, "%.1f").c_str(), cell(r.V_xc, "%.1f").c_str(),
        cell(100 * spread, "%.2f").c_str(), r.V_analytic, cell(1e-6 * r.G0, "%.1f").c_str(),
        1e-6 * r.G0_analytic, cell(r.n_local, "%.3f").c_str(),
        cell(1e-3 * r.cutoff, "%.1f").c_str());
  }
  std::fclose(f);
  std::fclose(md);
  if (!o.no_plot)
    plot::png(out + ".png",
              "set logscale xy\nset xlabel \"mean confining stress {/Symbol s}' [kPa]\"\nset ylabel 'G_0 "
              "[MPa]'\nset key top left font ',9'\n" +
                  plots,
              100 + 550 * static_cast<int>(panels.size()), 600);
  std::printf("g0-table: %zu rows, %zu packing/roughness groups: %s.csv, %s.fits.csv, %s.md\n",
              rows.size(), groups.size(), out.c_str(), out.c_str(), out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "g0-table: G0 = rho_d V_S^2 against sigma' per packing and S_q, the local exponent n, "
      "power-law fits and\n"
      "the analytical model (paper Fig. 8, Tables 1-2). FILE: CSV with columns "
      "packing,S_q,sigma,layers,\n"
      "void_ratio,C_N,V_pp,V_dl,V_xc,cutoff_Hz (empty cell: no answer)."};
  app.name("g0-table");
  Options o;
  app.add_option("--results", o.results, "the study's results.csv")->required();
  app.add_option("--study", o.study,
                 "the material (default: the study.toml beside FILE, else the paper's)");
  app.add_option("--out", o.out, "output prefix");
  app.add_flag("--no-plot", o.no_plot, "no PNG figure");
  return tool::run(app, argc, argv, [&] { return run(o); });
}
