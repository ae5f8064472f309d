// paper-figures: the paper's figures of the contact law and of the waves for any study, drawn as
// the paper draws them, each from a table written beside it:
//   fig2  a_rough / a_smooth against the roughness index alpha (Eqs. 13-14): the law beside Yimsiri
//   &
//         Soga's relation (the law is universal in alpha for given delta_1/S_q* and delta_2/S_q*);
//   fig3  N against delta and k_N against N for each S_q of the study (sphere-sphere contacts of
//   its
//         material, Eqs. 1-12), the stage boundaries N_T1, N_T2 (Eqs. 3-4) marked;
//   fig5  displacement traces along the line of the smooth and the roughest state of one packing at
//         the lowest stress, side by side (RDP as in the paper when the study has it);
//   fig6  received stress for each S_q at 0.1, 0.3 and 1 MPa (those of the study's stresses), a
//   panel
//         per packing;
//   fig7  gain factors for each S_q at 0.1 and 1 MPa, a panel per packing, cut-offs marked.
// The wave records are the study's own (study/jobs.h), read through the strict CSV reader. Writes
// DIR/figN.csv, DIR/figN.png and DIR/figures.md (the report's section). --keep writes instead the
// wave records these figures use, at plot resolution, for a folder of records (bench/paper_records.sh),
// from which --available draws them again.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/csv_reader.h"
#include "common/format.h"
#include "common/plot.h"
#include "common/tool.h"
#include "rough_law.h"
#include "study/jobs.h"
#include "study/manifest.h"
#include "study/study_file.h"
#include "wave/spectrum.h"

namespace {

struct Options {
  std::string study, dir;
  bool no_plot = false, available = false;
  std::string keep;  // --keep DIR
};

// --available (a folder of records, bench/paper_records.sh): a wave record a figure needs and the
// folder does not hold is left out of that figure and named in figures.md; otherwise its absence is
// the reader's error, naming the file.
struct Inputs {
  bool only_available = false;
  std::vector<std::string> missing;
  std::vector<std::string> without_spectrum;  // waves with no spectrum to draw, with the reason
  bool have(const std::initializer_list<std::string> &paths) {
    if (!only_available) return true;
    bool all = true;
    for (const auto &p : paths)
      if (!std::filesystem::exists(p)) {
        missing.push_back(p);
        all = false;
      }
    return all;
  }
};

FILE *open_out(const std::string &path) {
  FILE *f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  return f;
}

std::string um(double S_q) {
  return rough::Material::number(1e6 * S_q);
}
std::string MPa(double sigma) {
  return rough::Material::number(1e-6 * sigma);
}

// Fig. 2 over alpha in [0.01, 10]: the worst relative difference of the law from Eq. 14 on [0.01,
// 5] (the range the unit test holds) is printed.
std::string figure_2(const study::Study &s, const std::string &dir, bool plots) {
  const rough::Material &m = s.material;
  FILE *f = open_out(dir + "/fig2.csv");
  std::fprintf(f, "alpha,a_ratio_law,a_ratio_yimsiri_soga\n");
  double worst = 0, worst_alpha = 0;
  for (int i = 0; i <= 200; ++i) {
    const double alpha = 0.01 * std::pow(1e3, i / 200.0);
    const double law = rough::contact_radius_ratio(
        alpha, m.delta_1_coefficient, m.delta_2_coefficient, m.E_star(), m.R_star_pair(), 1.0);
    const double ys = rough::yimsiri_soga_radius_ratio(alpha);  // Eq. 14
    if (alpha <= 5 && std::fabs(law - ys) / ys > worst)
      worst = std::fabs(law - ys) / ys, worst_alpha = alpha;
    std::fprintf(f, "%.6g,%.9g,%.9g\n", alpha, law, ys);
  }
  std::fclose(f);
  if (plots)
    plot::png(
        dir + "/fig2.png",
        "set logscale x\nset xlabel 'roughness index {/Symbol a} = S_q^* / {/Symbol d}_{smooth}'\n"
        "set ylabel 'a_{rough} / a_{smooth}'\nset key top left\n"
        "set title 'Contact radius ratio (paper Fig. 2; {/Symbol d}_1 = " +
            rough::Material::number(m.delta_1_coefficient) +
            " S_q^*, {/Symbol d}_2 = " + rough::Material::number(m.delta_2_coefficient) +
            " S_q^*)'\nplot " + plot::quoted(dir + "/fig2.csv") +
            " using 1:2 with lines lw 2 title 'this law (Eqs. 5-7)', '' using 1:3 with lines lw 2 "
            "dt 2 "
            "title 'Yimsiri and Soga (Eq. 14)'",
        800, 550);
  char b[200];
  std::snprintf(b, sizeof b,
                "largest difference from Eq. 14 for alpha in [0.01, 5]: %.2f %% (alpha = %.3g)",
                100 * worst, worst_alpha);
  return b;
}

// Fig. 3 from the smallest overlap of interest (N = N_T1/100 of the smoothest rough S_q) to N = 100
// N_T2 of the roughest.
std::string figure_3(const study::Study &s, const std::string &dir, bool plots) {
  rough::Material m = s.material;
  const double E_star = m.E_star(), R_star = m.R_star_pair();
  double S_min = 0, S_max = 0;
  for (double q : s.roughness)
    if (q > 0) S_min = S_min > 0 ? std::min(S_min, q) : q, S_max = std::max(S_max, q);
  double N_lo = 1e-4, N_hi = 10.0;
  if (S_max > 0) {
    // N_T2 / 100 is Eq. 3's N_T1 for either law (the Cavarretta law has no asperity stage, N_T1 = 0)
    m.S_q = S_min;
    N_lo = 1e-4 * rough::N_T2(m.stages_pair(), E_star, R_star);
    m.S_q = S_max;
    N_hi = 1e2 * rough::N_T2(m.stages_pair(), E_star, R_star);
  }
  FILE *f = open_out(dir + "/fig3.csv");
  FILE *g = open_out(dir + "/fig3_boundaries.csv");
  std::fprintf(f, "S_q,delta,N,k_N,stage\n");
  std::fprintf(g, "S_q,N_T1,N_T2,delta_T1,delta_T2,k_N_T1,k_N_T2\n");
  std::string plots_N, plots_k, marks;
  int style = 1;
  for (double q : s.roughness) {
    m.S_q = q;
    const rough::Stages st = m.stages_pair();
    for (int i = 0; i <= 300; ++i) {
      const double N = N_lo * std::pow(N_hi / N_lo, i / 300.0);
      const double delta = rough::overlap_at(st, E_star, R_star, N);
      const rough::NormalContact c = rough::normal_contact(st, E_star, R_star, delta);
      std::fprintf(f, "%.6g,%.9g,%.9g,%.9g,%s\n", q, delta, c.N, c.k_N,
                   rough::stage_name(rough::stage_at(st, delta)));
    }
    if (q > 0) {
      const double N_T1 = rough::N_T1(st, E_star, R_star), N_T2 = rough::N_T2(st, E_star, R_star);
      std::fprintf(g, "%.6g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", q, N_T1, N_T2, st.delta_T1,
                   st.delta_T2, rough::normal_contact(st, E_star, R_star, st.delta_T1).k_N,
                   rough::normal_contact(st, E_star, R_star, st.delta_T2).k_N);
    }
    const std::string pick = "(strcol(1) eq '" + rough::Material::number(q) + "' ? $";
    const std::string title = "'S_q = " + um(q) + " {/Symbol m}m'";
    plots_N += std::string(plots_N.empty() ? "plot " : ", ") + plot::quoted(dir + "/fig3.csv") +
               " using ($2*1e6):" + pick + "3 : NaN) with lines lw 2 lc " + std::to_string(style) +
               " title " + title;
    plots_k += std::string(plots_k.empty() ? "plot " : ", ") + plot::quoted(dir + "/fig3.csv") +
               " using 3:" + pick + "4 : NaN) with lines lw 2 lc " + std::to_string(style) +
               " title " + title;
    ++style;
  }
  std::fclose(f);
  std::fclose(g);
  if (S_max > 0) {
    const std::string b = plot::quoted(dir + "/fig3_boundaries.csv");
    plots_N += ", " + b +
               " using ($4*1e6):2 with points pt 7 lc rgb 'black' title 'N_{T1}', '' using "
               "($5*1e6):3 with points pt 5 lc rgb 'black' title 'N_{T2}'";
    plots_k += ", " + b +
               " using 2:6 with points pt 7 lc rgb 'black' title 'N_{T1}', '' using 3:7 with "
               "points pt 5 lc rgb 'black' title 'N_{T2}'";
  }
  if (plots)
    plot::png(dir + "/fig3.png",
              "set multiplot layout 1,2 title 'Normal contact law, sphere-sphere (paper Fig. 3)'\n"
              "set logscale xy\nset key top left\nset xlabel 'overlap {/Symbol d} [{/Symbol m}m]'\n"
              "set ylabel 'N [N]'\nset datafile separator ','\n" +
                  plots_N + "\nset xlabel 'N [N]'\nset ylabel 'k_N [N/m]'\n" + plots_k +
                  "\nunset multiplot",
              1200, 550);
  return "stage boundaries: fig3_boundaries.csv";
}

// The study's stresses closest to the paper's choices (exactly those when the study has them).
std::vector<double> pick_stresses(const std::vector<double> &stresses,
                                  const std::vector<double> &wanted) {
  std::vector<double> out;
  for (double w : wanted) {
    double best = stresses.front();
    for (double s : stresses)
      if (std::fabs(std::log(s / w)) < std::fabs(std::log(best / w))) best = s;
    if (std::find(out.begin(), out.end(), best) == out.end()) out.push_back(best);
  }
  return out;
}

const study::Job &job_at(const std::vector<study::Job> &jobs, const std::string &packing,
                         double S_q, double sigma) {
  for (const auto &j : jobs)
    if (j.packing == packing && j.S_q_m == S_q && j.sigma_Pa == sigma) return j;
  throw std::runtime_error("no wave for " + packing + " S_q " + rough::Material::number(S_q));
}

// Fig. 5's packing (RDP as in the paper when the study has it) and its two roughnesses
std::string figure_5_packing(const study::Study &s) {
  return s.has_packing("rdp") ? "rdp" : s.packings.front();
}
std::vector<double> figure_5_roughness(const study::Study &s) {
  return {*std::min_element(s.roughness.begin(), s.roughness.end()),
          *std::max_element(s.roughness.begin(), s.roughness.end())};
}
// the stresses of Figs. 6 and 7 (those of the paper's the study has)
std::vector<double> figure_6_stresses(const study::Study &s) {
  return pick_stresses(s.stresses, {1e5, 3e5, 1e6});
}
std::vector<double> figure_7_stresses(const study::Study &s) {
  return pick_stresses(s.stresses, {1e5, 1e6});
}

std::string figure_5(const study::Study &s, const std::vector<study::Job> &jobs,
                     const std::string &dir, bool plots, Inputs &in) {
  const std::string packing = figure_5_packing(s);
  std::string panels;
  std::vector<std::string> drawn;  // the traces in gnuplot's form, removed once drawn
  double t_max = 0;  // one time axis for both panels
  for (double q : figure_5_roughness(s)) {
    const study::Job &j = job_at(jobs, packing, q, s.stresses.front());
    if (!in.have({j.wave + ".line_traces.csv", j.wave + ".arrivals.csv", j.wave + ".velocity.csv"}))
      continue;
    const csv::Table traces(j.wave + ".line_traces.csv"), arrivals(j.wave + ".arrivals.csv");
    const csv::Table velocity(j.wave + ".velocity.csv");
    std::string V = "no answer";
    for (std::size_t r = 0; r < velocity.rows(); ++r)
      if (velocity.text(r, "method") == "dl-dt" && velocity.text(r, "status") == "ok")
        V = format::cell(velocity.number(r, "V_m_per_s"), "%.1f") + " m/s";
    t_max = std::max(t_max, traces.number(traces.rows() - 1, "t_ms"));
    // gnuplot reads a wide table once per column (137 passes per panel, 5 s of the report): the
    // traces go to it one after the other, a blank line between spheres, and are drawn in one pass
    const std::string data = dir + "/fig5." + std::to_string(drawn.size()) + ".traces.tmp";
    if (plots) {
      std::vector<double> t(traces.rows());
      for (std::size_t r = 0; r < t.size(); ++r) t[r] = traces.number(r, "t_ms");
      const std::size_t t_column = traces.column("t_ms");
      FILE *f = open_out(data);
      std::fprintf(f, "t_ms,trace_mm\n");
      for (std::size_t c = 0; c < traces.columns(); ++c) {
        if (c == t_column) continue;
        for (std::size_t r = 0; r < t.size(); ++r)
          std::fprintf(f, "%.9g,%.9g\n", t[r], traces.number_at(r, c));
        std::fprintf(f, "\n");
      }
      std::fclose(f);
    }
    drawn.push_back(data);
    // records written before the maxima off the line were left out have no on_line column
    const auto &header = arrivals.header();
    const bool marked = std::find(header.begin(), header.end(), "on_line") != header.end();
    std::size_t left_out = 0;
    for (std::size_t r = 0; marked && r < arrivals.rows(); ++r)
      left_out += arrivals.number(r, "on_line") == 0;
    panels += "set title '" + packing + ", S_q = " + um(q) + " {/Symbol m}m, " + MPa(j.sigma_Pa) +
              " MPa: V_{S,dL/dt} = " + V + "'\nplot " + plot::quoted(data) +
              " using 1:2 with lines lc rgb '#606060' notitle, " +
              plot::arrival_maxima(j.wave + ".arrivals.csv", 0.5, marked, left_out) + "\n";
  }
  if (panels.empty()) return "";  // (--available: neither wave's record is in the folder)
  if (plots)
    plot::png(dir + "/fig5.png",
              "set multiplot layout 1,2\nset xlabel 't [ms]'\nset ylabel 'z [mm] (traces: "
              "displacement along the "
              "pulse)'\nset key top left\nset xrange [0:" +
                  rough::Material::number(t_max) + "]\n" + panels + "unset multiplot",
              1400, 700);
  if (plots)
    for (const auto &d : drawn) std::remove(d.c_str());
  return packing;
}

// Figs. 6 and 7: long tables (packing, S_q, sigma, then the record), each curve a contiguous range of
// data rows that gnuplot reads with `every` (a filter on the columns parsed the whole table once per
// curve: 13 of the report's 19 s on the fit preset's study).
// Returns whether each figure has a panel.
std::pair<bool, bool> figures_6_7(const study::Study &s, const std::vector<study::Job> &jobs,
                                  const std::string &dir, bool plots, Inputs &in) {
  const std::vector<double> s6 = figure_6_stresses(s), s7 = figure_7_stresses(s);
  FILE *f6 = open_out(dir + "/fig6.csv"), *f7 = open_out(dir + "/fig7.csv"),
       *c7 = open_out(dir + "/fig7_cutoffs.csv");
  std::fprintf(f6, "packing,S_q,sigma,t_ms,sigma_receiver_Pa\n");
  std::fprintf(f7, "packing,S_q,sigma,f_kHz,gain\n");
  std::fprintf(c7, "packing,S_q,sigma,cutoff_kHz,gain_at_cutoff\n");
  std::string p6, p7;  // the panels (a packing without any of the curve's records has none)
  int n6 = 0, n7 = 0;
  std::size_t rows6 = 0, rows7 = 0;  // data rows written to fig6.csv, fig7.csv
  // one curve of a long table: its data rows [first, rows) of this wave, colour by S_q, dash by
  // stress (a wave without rows draws nothing)
  const auto add_curve = [](std::string &plot_command, const std::string &table,
                            std::size_t first, std::size_t rows, const study::Job &j, int colour,
                            int dash) {
    if (rows == first) return;
    plot_command += std::string(plot_command.empty() ? "plot " : ", ") + plot::quoted(table) +
                    " every ::" + std::to_string(first) + "::" + std::to_string(rows - 1) +
                    " using 4:5 with lines lw 2 lc " + std::to_string(colour) + " dt " +
                    std::to_string(dash) + " title '" + um(j.S_q_m) + " {/Symbol m}m, " +
                    MPa(j.sigma_Pa) + " MPa'";
  };
  for (const auto &packing : s.packings) {
    std::string c6, cc7;
    int colour = 1;
    for (double q : s.roughness) {
      int dash = 1;
      for (double sigma : s6) {
        const study::Job &j = job_at(jobs, packing, q, sigma);
        if (!in.have({j.wave + ".signals.csv"})) continue;
        const csv::Table t(j.wave + ".signals.csv");
        const std::size_t first = rows6;
        for (std::size_t r = 0; r < t.rows(); ++r, ++rows6)
          std::fprintf(f6, "%s,%s,%s,%.9g,%.9g\n", packing.c_str(), j.S_q.c_str(), j.sigma.c_str(),
                       t.number(r, "t_ms"), t.number(r, "sigma_receiver_Pa"));
        add_curve(c6, dir + "/fig6.csv", first, rows6, j, colour, dash++);
      }
      dash = 1;
      for (double sigma : s7) {
        const study::Job &j = job_at(jobs, packing, q, sigma);
        if (!in.have({j.wave + ".cutoff.csv"})) continue;
        const csv::Table cut(j.wave + ".cutoff.csv");
        // a wave with no P-P transit has no window for its spectrum, nor one whose record ends
        // inside the window (wave-spectrum): its cut-off record says so, and the figure names it
        // instead of drawing it
        if (wave::has_no_spectrum(cut.text(0, "status"))) {
          in.without_spectrum.push_back(std::filesystem::path(j.wave).filename().string() + ": " +
                                        cut.text(0, "status"));
          continue;
        }
        if (!in.have({j.wave + ".spectrum.csv"})) continue;
        const csv::Table t(j.wave + ".spectrum.csv");
        const std::size_t first = rows7;
        // (no gain where the transmitted spectrum is too small to divide by: NaN breaks the line)
        for (std::size_t r = 0; r < t.rows(); ++r, ++rows7)
          std::fprintf(f7, "%s,%s,%s,%.9g,%s\n", packing.c_str(), j.S_q.c_str(), j.sigma.c_str(),
                       t.number(r, "f_kHz"),
                       t.text(r, "gain").empty()
                           ? "NaN"
                           : rough::Material::number(t.number(r, "gain")).c_str());
        if (cut.text(0, "status") == "ok")
          std::fprintf(c7, "%s,%s,%s,%.9g,%.9g\n", packing.c_str(), j.S_q.c_str(), j.sigma.c_str(),
                       1e-3 * cut.number(0, "cutoff_Hz"),
                       cut.number(0, "threshold") * cut.number(0, "pass_band_gain"));
        add_curve(cc7, dir + "/fig7.csv", first, rows7, j, colour, dash++);
      }
      ++colour;
    }
    if (!c6.empty()) {
      p6 += "set title '" + packing + "'\n" + c6 + "\n";
      ++n6;
    }
    if (!cc7.empty()) {
      cc7 += ", " + plot::quoted(dir + "/fig7_cutoffs.csv") + " using 4:(strcol(1) eq '" + packing +
             "' ? $5 : NaN) with points pt 7 ps 1.2 lc rgb 'black' title 'cut-off'";
      p7 += "set title '" + packing + "'\n" + cc7 + "\n";
      ++n7;
    }
  }
  std::fclose(f6);
  std::fclose(f7);
  std::fclose(c7);
  const auto layout = [](int panels) {
    return "set multiplot layout 1," + std::to_string(panels) + "\n";
  };
  if (plots && n6 > 0)
    plot::png(dir + "/fig6.png",
              "set xlabel 't [ms]'\nset ylabel 'receiver stress change {/Symbol Ds}_x [Pa]'\nset key "
              "top right font ',8'\n" +
                  layout(n6) + p6 + "unset multiplot",
              600 * n6 + 200, 550);
  if (plots && n7 > 0)
    plot::png(dir + "/fig7.png",
              "set xlabel 'f [kHz]'\nset ylabel 'gain factor |R| / |T|'\nset key top right font "
              "',8'\nset xrange [0:*]\n" +
                  layout(n7) + p7 + "unset multiplot",
              600 * n7 + 200, 550);
  return {n6 > 0, n7 > 0};
}

// --keep: FROM at plot resolution as TO, for a folder of records: every k-th data row (k the least
// that keeps at most max_rows of them) and the last, as written (the same columns and digits), so
// that the figures drawn from the records are the run's at the resolution of the plot. FROM is read
// through the strict reader first: a cut or malformed record is refused, not kept.
std::size_t keep_reduced(const std::string &from, const std::string &to, std::size_t max_rows) {
  const csv::Table check(from);
  std::ifstream in(from);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> rows;
  while (std::getline(in, line))
    if (!line.empty()) rows.push_back(line);
  if (rows.size() != check.rows())
    throw std::runtime_error(from + ": " + std::to_string(rows.size()) + " lines but " +
                             std::to_string(check.rows()) + " rows read");
  const std::size_t stride = rows.size() <= max_rows ? 1 : (rows.size() + max_rows - 1) / max_rows;
  const std::string tmp = to + ".part";
  std::ofstream out(tmp);
  out << header << "\n";
  std::size_t kept = 0;
  for (std::size_t r = 0; r < rows.size(); ++r)
    if (r % stride == 0 || r + 1 == rows.size()) {
      out << rows[r] << "\n";
      ++kept;
    }
  out.close();
  if (!out) throw std::runtime_error("cannot write " + tmp);
  std::filesystem::rename(tmp, to);
  return kept;
}

// The wave records the figures use, at plot resolution, into DIR (bench/paper_records.sh: the
// records' waves/ folder). Only finished waves (their manifest written) of the study's folder.
int keep(const study::Study &s, const std::vector<study::Job> &jobs, const std::string &to) {
  std::filesystem::create_directories(to);
  struct Use {
    const study::Job *job;
    std::string suffix;
    std::size_t max_rows;
  };
  std::vector<Use> uses;
  // Fig. 5: 1,000 samples over the record (a 700-pixel panel); the maxima as they are
  for (double q : figure_5_roughness(s)) {
    const study::Job &j = job_at(jobs, figure_5_packing(s), q, s.stresses.front());
    uses.push_back({&j, "line_traces.csv", 1000});
    uses.push_back({&j, "arrivals.csv", std::numeric_limits<std::size_t>::max()});
  }
  // Fig. 6: 2,500 samples (about 30 per pulse period at 0.1 MPa); Fig. 7: 1,500 frequencies up to
  // 6 f0 (the spectrum is smooth: its rows come from an 8-times zero-padded FFT)
  for (const auto &packing : s.packings)
    for (double q : s.roughness) {
      for (double sigma : figure_6_stresses(s))
        uses.push_back({&job_at(jobs, packing, q, sigma), "signals.csv", 2500});
      for (double sigma : figure_7_stresses(s))
        uses.push_back({&job_at(jobs, packing, q, sigma), "spectrum.csv", 1500});
    }
  int files = 0;
  std::set<std::string> done;  // (a study of one roughness: Fig. 5's two states are one)
  for (const auto &u : uses) {
    const std::string from = u.job->wave + "." + u.suffix;
    if (done.count(from) || !std::filesystem::exists(u.job->wave + ".manifest.toml") ||
        !std::filesystem::exists(from))
      continue;  // (unfinished, or no spectrum: a wave without a P-P arrival)
    done.insert(from);
    const std::string name = std::filesystem::path(from).filename().string();
    // a wave on record from another result is not mixed with this one's traces
    const std::string manifest = u.job->wave + ".manifest.toml",
                      on_record = to + "/" + std::filesystem::path(manifest).filename().string();
    if (std::filesystem::exists(on_record) &&
        study::file_digest(on_record) != study::file_digest(manifest))
      throw std::runtime_error(on_record + ": the records hold this wave from another result than " +
                               u.job->wave + " (manifests differ); its traces are not kept");
    const std::size_t kept = keep_reduced(from, to + "/" + name, u.max_rows);
    std::printf("kept %s (%zu rows)\n", name.c_str(), kept);
    ++files;
  }
  std::printf("paper-figures: %d wave records of the figures kept at plot resolution in %s\n", files,
              to.c_str());
  return 0;
}

int run(const Options &o) {
  const study::Study s = study::read_study(o.study);
  const std::vector<study::Job> jobs = study::jobs_of(s, o.dir);
  if (!o.keep.empty()) return keep(s, jobs, o.keep);
  const bool plots = !o.no_plot;
  Inputs in;
  in.only_available = o.available;
  const std::string fit = figure_2(s, o.dir, plots);
  figure_3(s, o.dir, plots);
  const std::string packing = figure_5(s, jobs, o.dir, plots, in);
  const auto [has_6, has_7] = figures_6_7(s, jobs, o.dir, plots, in);
  FILE *md = open_out(o.dir + "/figures.md");
  std::fprintf(md,
               "## The contact law (paper Figs. 2-3)\n\n![contact radius ratio](fig2.png)\n\n"
               "The law's a_rough/a_smooth against Eq. 14: %s (fig2.csv).\n\n![N and k_N](fig3.png)\n\n"
               "## Waves (paper Figs. 5-7)\n\n",
               fit.c_str());
  if (!packing.empty())
    std::fprintf(md,
                 "Displacements along the line, smooth and roughest state of %s at the lowest stress "
                 "(Fig. 5):\n\n![traces](fig5.png)\n\n",
                 packing.c_str());
  if (has_6) std::fprintf(md, "Received stress (Fig. 6):\n\n![received](fig6.png)\n\n");
  if (has_7) std::fprintf(md, "Gain factors, cut-offs marked (Fig. 7):\n\n![gain](fig7.png)\n\n");
  if (o.available)
    std::fprintf(md, "In a folder of records the wave traces are kept at the resolution of the plots "
                     "(`paper-figures --keep`: every k-th row of the run's, at most 1,000 for Fig. 5, "
                     "2,500 for Fig. 6 and 1,500 frequencies for Fig. 7).\n\n");
  if (!in.without_spectrum.empty()) {
    std::fprintf(md, "Left out of Fig. 7, having no spectrum:\n\n");
    for (const auto &w : in.without_spectrum) std::fprintf(md, "- %s\n", w.c_str());
    std::fprintf(md, "\n");
  }
  if (!in.missing.empty()) {
    std::fprintf(md,
                 "Not in this folder's records, so left out of the figures above (%zu files; the "
                 "run's own folder held them):\n\n",
                 in.missing.size());
    for (const auto &m : in.missing)
      std::fprintf(md, "- `%s`\n", std::filesystem::path(m).filename().c_str());
  }
  std::fclose(md);
  std::printf("paper-figures: %s; figures 2, 3%s%s%s in %s%s\n", fit.c_str(),
              packing.empty() ? "" : ", 5", has_6 ? ", 6" : "", has_7 ? ", 7" : "", o.dir.c_str(),
              in.missing.empty() ? "" : (" (" + std::to_string(in.missing.size()) +
                                         " wave records not in the folder left out)").c_str());
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "paper-figures: the paper's Figs. 2, 3 (contact law) and 5, 6, 7 (waves) for a finished "
      "study\n"
      "(scripts/study.sh), each with its table: DIR/figN.csv, DIR/figN.png, DIR/figures.md"};
  app.name("paper-figures");
  Options o;
  app.add_option("--study", o.study, "the study file (DIR/study.toml)")->required();
  app.add_option("--dir", o.dir, "the study's folder")->required();
  app.add_flag("--no-plot", o.no_plot, "tables only");
  app.add_flag("--available", o.available,
               "a folder of records: leave out of the figures the wave records it does not hold, "
               "naming them in figures.md");
  app.add_option("--keep", o.keep,
                 "instead of drawing: write the finished wave records the figures use, at plot "
                 "resolution, into this folder (a folder of records' waves/)");
  return tool::run(app, argc, argv, [&] { return run(o); });
}
