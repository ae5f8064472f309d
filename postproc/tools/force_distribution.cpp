// force-distribution: cumulative distribution of the contact normal forces of saved states with
// N_T1 (Eq. 3) marked for the roughnesses given (paper Fig. 9), and the fraction of contacts above
// N_T1. Reads PREFIX.forces.csv (written by packing-state). Writes OUT.csv, OUT.fractions.csv and
// OUT.png.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "common/tool.h"
#include "common/plot.h"
#include "common/csv_reader.h"
#include "study/material_source.h"
#include "wave/analytic.h"

namespace {

struct Options {
  std::string states, labels, S_q = "0.5e-6 1e-6", out = "force_distribution";
  bool no_plot = false;
};

std::vector<std::string> split(const std::string &s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

int run(const Options &o) {
  const auto states = split(o.states, ',');
  auto labels = split(o.labels, ',');
  if (labels.empty()) labels = states;
  if (labels.size() != states.size()) throw tool::UsageError("--labels needs one label per state");
  std::vector<double> roughness;
  for (const auto &s : split(o.S_q, ' ')) {
    char *end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (*end != '\0' || !(v >= 0) || !std::isfinite(v))
      throw tool::UsageError("--S_q: '" + s + "' is not a roughness >= 0 m");
    if (v > 0) roughness.push_back(v);  // smooth contacts have no N_T1
  }
  const std::string out = o.out;
  // the material of the first state (its manifest); N_T1 of sphere-sphere contacts of each S_q
  rough::Material m = study::material_of_state(states.front());
  std::vector<double> N_T1;
  for (double S_q : roughness) {
    m.S_q = S_q;
    N_T1.push_back(rough::N_T1(m.stages_pair(), m.E_star(), m.R_star_pair()));
  }
  FILE *f = std::fopen((out + ".csv").c_str(), "w");
  FILE *g = std::fopen((out + ".fractions.csv").c_str(), "w");
  if (!f || !g) throw std::runtime_error("cannot write " + out + ".csv");
  std::fprintf(f, "label,N,cumulative_fraction\n");
  std::fprintf(g, "label,contacts,mean_N,S_q,N_T1,fraction_above_N_T1\n");
  std::string plots;
  double N_min = HUGE_VAL, N_max = 0;
  for (std::size_t s = 0; s < states.size(); ++s) {
    const csv::Table rows(states[s] + ".forces.csv");
    // forces.csv has no row count of its own; packing-state writes one row per sphere-sphere
    // contact and their number into the summary beside it, so a deleted or repeated row shows.
    const csv::Table summary(states[s] + ".summary.csv");
    const double pair_contacts = summary.number(0, "pair_contacts");
    if (static_cast<double>(rows.rows()) != pair_contacts)
      throw csv::FormatError(states[s] + ".forces.csv: " + std::to_string(rows.rows()) +
                             " contacts, but " + states[s] + ".summary.csv (pair_contacts) says " +
                             rough::Material::number(pair_contacts));
    std::vector<double> N;
    for (std::size_t i = 0; i < rows.rows(); ++i)
      if (rows.number(i, "N") > 0) N.push_back(rows.number(i, "N"));
    if (N.empty()) throw std::runtime_error(states[s] + ".forces.csv: no positive contact force");
    std::sort(N.begin(), N.end());
    double mean = 0;
    for (double x : N) mean += x / N.size();
    for (std::size_t i = 0; i < N.size(); ++i)
      std::fprintf(f, "%s,%.9g,%.9g\n", labels[s].c_str(), N[i], (i + 1.0) / N.size());
    N_min = std::min(N_min, N.front());
    N_max = std::max(N_max, N.back());
    std::string title = labels[s];
    for (std::size_t k = 0; k < roughness.size(); ++k) {
      const double above =
          static_cast<double>(N.end() - std::upper_bound(N.begin(), N.end(), N_T1[k])) / N.size();
      char b[96];
      std::snprintf(b, sizeof b, "%s %.1f %% above N_{T1}(%.2g {/Symbol m}m)", k ? "," : ":",
                    100 * above, 1e6 * roughness[k]);
      title += b;
      std::fprintf(g, "%s,%zu,%.9g,%.9g,%.9g,%.9g\n", labels[s].c_str(), N.size(), mean,
                   roughness[k], N_T1[k], above);
      std::printf(
          "%s: %zu contacts, mean N %.4g N; S_q %.3g m: N_T1 %.4g N, %.2f %% of contacts above\n",
          labels[s].c_str(), N.size(), mean, roughness[k], N_T1[k], 100 * above);
    }
    // the figure reads each state's rows from OUT.csv; the fractions above N_T1 in the legend
    plots += std::string(plots.empty() ? "plot " : ", ") + plot::quoted(out + ".csv") +
             " using 2:(strcol(1) eq " + plot::quoted(labels[s]) +
             " ? $3 : NaN) with steps lw 2 title " + plot::quoted(title);
  }
  // every N_T1 marker inside the axis, whatever the forces' range
  for (double x : N_T1) N_min = std::min(N_min, x), N_max = std::max(N_max, x);
  std::fclose(f);
  std::fclose(g);
  std::string marks;
  for (std::size_t k = 0; k < roughness.size(); ++k) {
    char b[300];
    std::snprintf(
        b, sizeof b,
        "set arrow from %.9g, graph 0 to %.9g, graph 1 nohead dt 2 lw 2 lc rgb 'red'\nset label "
        "'N_{T1}, S_q = %.2g {/Symbol m}m' at %.9g, graph %.2f offset 0.5,0 tc rgb 'red'\n",
        N_T1[k], N_T1[k], 1e6 * roughness[k], N_T1[k], 0.15 + 0.1 * k);
    marks += b;
  }
  if (!o.no_plot)
    plot::png(out + ".png",
              "set logscale x\nset xrange [" + rough::Material::number(N_min / 2) + ":" +
                  rough::Material::number(2 * N_max) +
                  "]\nset xlabel 'contact normal force N [N]'\nset ylabel 'cumulative "
              "fraction'\n"
              "set title 'Contact normal forces (paper Fig. 9)'\nset key bottom right\n" +
                  marks + plots);
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "force-distribution: cumulative distribution of N (PREFIX.forces.csv) per state, N_T1 (Eq. "
      "3) of\n"
      "sphere-sphere contacts for each S_q > 0 (material of the first state's manifest), and the "
      "fraction of\n"
      "contacts with N > N_T1 (paper Fig. 9)"};
  app.name("force-distribution");
  Options o;
  app.add_option("--states", o.states, "state prefixes, comma-separated")->required();
  app.add_option("--labels", o.labels,
                 "one label per state, comma-separated (default: the prefixes)");
  app.add_option("--S_q", o.S_q,
                 "roughness values whose N_T1 is marked [m], space-separated (0 is skipped)");
  app.add_option("--out", o.out, "output prefix");
  app.add_flag("--no-plot", o.no_plot, "no PNG figure");
  return tool::run(app, argc, argv, [&] { return run(o); });
}
