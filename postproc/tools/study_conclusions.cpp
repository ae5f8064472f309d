// study-conclusions: the paper's conclusions, each held against a finished study
// (scripts/study.sh): a line each saying whether it holds here, with the numbers, or why the study
// cannot test it. Reads DIR/g0.csv and DIR/g0.fits.csv (g0-table) and DIR/forces.fractions.csv
// (force-distribution); writes DIR/conclusions.md. With --expect ID,... it exits 4 unless each of
// those holds (the tests; 1 and 2 stay bad input and usage).
//
// Criteria (the paper states most conclusions in words; the thresholds are ours, stated here):
//   pp_within_3_percent     |V_S,P-P / V_S,dL/dt - 1| <= 3 % for every wave (paper, Tables 1-2)
//   vs_falls_with_roughness V_S,P-P falls strictly with S_q at every stress of every packing
//   g0_fall_fades           1 - G0(S_q max)/G0(0) is smaller at the highest stress than at the
//   lowest cutoff_falls            the cut-off falls strictly with S_q at the lowest stress
//   cutoff_difference_fades the relative cut-off fall is smaller at the highest stress than at the
//                           lowest
//   n_rises_with_roughness  the fitted n rises strictly with S_q for every packing
//   n_approaches_smooth     |n_local(rough) - n_local(smooth)| is smaller between the two highest
//                           stresses than between the two lowest
//   rlp_less_sensitive      the G0 fall at the lowest stress and largest S_q is smaller for RLP
//   than
//                           for RDP
//   e_changes_little        the void-ratio correction F(e) = (2.17 - e)^2 / (1 + e) (Iwasaki &
//                           Tatsuoka 1977, the correction the paper did not apply) between the
//                           smooth and the roughest state is below a tenth of the G0 fall at every
//                           stress where the fall exceeds 2 %
//   fcc_matches_analytic    |G0_analytic / G0 - 1| <= 5 % for every FCC wave ("a good match")
//   analytic_above_random   G0_analytic > G0 for every wave of a random packing
//   fcc_below_N_T1          every FCC contact has N < N_T1 at the lowest stress for S_q = 0.5 um
//                           (Fig. 9; then also for larger S_q, whose N_T1 is larger)
//   random_above_N_T1       at S_q = 0.5 um, more than 5 % of the contacts of each random packing
//                           exceed N_T1 ("a significant proportion"; the paper says it of 0.5 um)
//   rlp_more_above_N_T1     that fraction is larger for RLP than for RDP
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/csv_reader.h"
#include "common/format.h"
#include "common/tool.h"
#include "material.h"

namespace {

struct Options {
  std::string dir, expect, out;
};

struct Row {
  std::string packing;
  double S_q = 0, sigma = 0, e = 0, V_pp = NAN, V_dl = NAN, G0 = NAN, G0_analytic = NAN,
         n_local = NAN, cutoff = NAN;
};

std::string num(double v, const char *fmt = "%.3g") {
  return format::cell(v, fmt);
}
std::string percent(double v) {
  return num(100 * v, "%.2f") + " %";
}
std::string where(const Row &r) {
  return r.packing + " S_q " + num(1e6 * r.S_q) + " um, " + num(1e-6 * r.sigma) + " MPa";
}

enum class Verdict { holds, fails, untested };

struct Conclusion {
  std::string id, paper;  // the id the tests name, the paper's words
  Verdict verdict = Verdict::untested;
  std::string numbers;
  void append(const std::string &text) { numbers += (numbers.empty() ? "" : "; ") + text; }
};

// Whether the values fall (or rise) strictly in the order given, with them as "a > b > c".
bool monotone(const std::vector<double> &values, bool falling, const char *fmt,
              std::string &chain) {
  bool ok = true;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k > 0 && !(falling ? values[k] < values[k - 1] : values[k] > values[k - 1])) ok = false;
    chain += (k ? (falling ? " > " : " < ") : "") + num(values[k], fmt);
  }
  return ok;
}

class Study {
 public:
  explicit Study(const std::string &dir) {
    const csv::Table t(dir + "/g0.csv");
    for (std::size_t i = 0; i < t.rows(); ++i) {
      Row r;
      r.packing = t.text(i, "packing");
      r.S_q = t.number(i, "S_q");
      r.sigma = t.number(i, "sigma");
      r.e = t.number(i, "void_ratio");
      r.V_pp = t.number_or_nan(i, "V_pp");
      r.V_dl = t.number_or_nan(i, "V_dl");
      r.G0 = t.number_or_nan(i, "G0_MPa");
      r.G0_analytic = t.number_or_nan(i, "G0_analytic_MPa");
      r.n_local = t.number_or_nan(i, "n_local");
      r.cutoff = t.number_or_nan(i, "cutoff_kHz");
      rows.push_back(r);
      packings.insert(r.packing);
      roughness.insert(r.S_q);
      stresses.insert(r.sigma);
    }
    const csv::Table fits(dir + "/g0.fits.csv");
    for (std::size_t i = 0; i < fits.rows(); ++i)
      n_fit[{fits.text(i, "packing"), fits.number(i, "S_q")}] = fits.number_or_nan(i, "n_fit");
    const std::string fractions = dir + "/forces.fractions.csv";
    // (force-distribution writes no rows when every S_q is 0: no N_T1 to hold the forces against)
    if (*roughness.rbegin() > 0 && std::filesystem::exists(fractions)) {
      const csv::Table f(fractions);
      for (std::size_t i = 0; i < f.rows(); ++i)
        above[{f.text(i, "label"), f.number(i, "S_q")}] = f.number(i, "fraction_above_N_T1");
    }
  }
  const Row *at(const std::string &p, double S_q, double sigma) const {
    for (const auto &r : rows)
      if (r.packing == p && r.S_q == S_q && r.sigma == sigma) return &r;
    return nullptr;
  }
  // a quantity of the rows of one packing and stress, in rising S_q (rows that are missing skipped)
  std::vector<double> over_roughness(const std::string &p, double sigma, double Row::*x) const {
    std::vector<double> out;
    for (double q : roughness)
      if (const Row *r = at(p, q, sigma)) out.push_back(r->*x);
    return out;
  }
  std::vector<Row> rows;
  std::set<std::string> packings;
  std::set<double> roughness, stresses;
  std::map<std::pair<std::string, double>, double> n_fit, above;
};

// 1 - X(S_q max) / X(smooth) at one stress for a quantity X of the rows; NaN when a row is missing
double fall(const Study &s, const std::string &p, double sigma, double Row::*x = &Row::G0) {
  const Row *smooth = s.at(p, *s.roughness.begin(), sigma);
  const Row *rough = s.at(p, *s.roughness.rbegin(), sigma);
  return smooth && rough ? 1 - rough->*x / (smooth->*x) : NAN;
}

double void_ratio_correction(double e) {
  return (2.17 - e) * (2.17 - e) / (1 + e);
}

std::vector<Conclusion> conclude(const Study &s) {
  std::vector<Conclusion> out;
  const auto add = [&](const std::string &id, const std::string &paper) -> Conclusion & {
    out.push_back({id, paper, Verdict::untested, ""});
    return out.back();
  };
  const bool two_roughness = s.roughness.size() >= 2 && *s.roughness.begin() == 0.0;
  const bool two_stresses = s.stresses.size() >= 2;
  const double low = *s.stresses.begin(), high = *s.stresses.rbegin();
  const bool random = s.packings.count("rdp") || s.packings.count("rlp");

  {
    Conclusion &c = add("pp_within_3_percent", "V_S,P-P is within 3 % of V_S,dL/dt");
    for (const auto &p : s.packings) {
      double worst = -1;
      const Row *w = nullptr;
      for (const auto &r : s.rows)
        if (r.packing == p && std::isfinite(r.V_pp) && std::isfinite(r.V_dl) &&
            std::fabs(r.V_pp / r.V_dl - 1) > worst)
          worst = std::fabs(r.V_pp / r.V_dl - 1), w = &r;
      if (!w) continue;
      c.append(p + " worst " + percent(worst) + " (" + where(*w) + ")");
      c.verdict = c.verdict == Verdict::fails || worst > 0.03 ? Verdict::fails : Verdict::holds;
    }
  }
  {
    Conclusion &c =
        add("vs_falls_with_roughness", "V_S decreases with increasing surface roughness");
    if (two_roughness) {
      c.verdict = Verdict::holds;
      for (const auto &p : s.packings)
        for (double sigma : s.stresses) {
          std::string chain;
          if (!monotone(s.over_roughness(p, sigma, &Row::V_pp), true, "%.1f", chain))
            c.verdict = Verdict::fails;
          if (sigma == low || sigma == high)
            c.append(p + " " + num(1e-6 * sigma) + " MPa: " + chain + " m/s");
        }
    }
  }
  {
    Conclusion &c = add(
        "g0_fall_fades",
        "the reduction of G0 by roughness is substantial at low sigma' and fades as sigma' rises");
    if (two_roughness && two_stresses) {
      c.verdict = Verdict::holds;
      for (const auto &p : s.packings) {
        const double a = fall(s, p, low), b = fall(s, p, high);
        if (!(b < a)) c.verdict = Verdict::fails;
        c.append(p + " " + percent(a) + " at " + num(1e-6 * low) + " MPa, " + percent(b) + " at " +
                 num(1e-6 * high) + " MPa");
      }
    }
  }
  {
    Conclusion &c =
        add("cutoff_falls", "the maximum transmitted frequency falls with roughness at low sigma'");
    if (two_roughness) {
      c.verdict = Verdict::holds;
      for (const auto &p : s.packings) {
        std::string chain;
        if (!monotone(s.over_roughness(p, low, &Row::cutoff), true, "%.1f", chain))
          c.verdict = Verdict::fails;
        c.append(p + " " + num(1e-6 * low) + " MPa: " + chain + " kHz");
      }
    }
  }
  {
    Conclusion &c =
        add("cutoff_difference_fades",
            "the cut-off difference between roughnesses becomes less marked as sigma' rises");
    if (two_roughness && two_stresses) {
      c.verdict = Verdict::holds;
      for (const auto &p : s.packings) {
        const double a = fall(s, p, low, &Row::cutoff), b = fall(s, p, high, &Row::cutoff);
        if (!(b < a)) c.verdict = Verdict::fails;
        c.append(p + " fall " + percent(a) + " at " + num(1e-6 * low) + " MPa, " + percent(b) +
                 " at " + num(1e-6 * high) + " MPa");
      }
    }
  }
  {
    Conclusion &c = add("n_rises_with_roughness",
                        "surface roughness increases the exponent n of G0 ~ sigma'^n");
    if (two_roughness && two_stresses) {
      c.verdict = Verdict::holds;
      for (const auto &p : s.packings) {
        std::vector<double> n;
        for (double q : s.roughness)
          if (const auto it = s.n_fit.find({p, q}); it != s.n_fit.end()) n.push_back(it->second);
        std::string chain;
        if (!monotone(n, false, "%.3f", chain)) c.verdict = Verdict::fails;
        c.append(p + " n " + chain);
      }
    }
  }
  {
    Conclusion &c = add("n_approaches_smooth",
                        "as sigma' increases, n approaches the value for smooth contacts");
    if (two_roughness && s.stresses.size() >= 3) {
      c.verdict = Verdict::holds;
      const std::vector<double> st(s.stresses.begin(), s.stresses.end());
      for (const auto &p : s.packings) {
        // n_local of a row is the exponent between its stress and the one below
        const auto gap = [&](double sigma) {
          const Row *a = s.at(p, *s.roughness.begin(), sigma),
                    *b = s.at(p, *s.roughness.rbegin(), sigma);
          return a && b ? std::fabs(b->n_local - a->n_local) : NAN;
        };
        const double first = gap(st[1]), last = gap(st.back());
        if (!(last < first)) c.verdict = Verdict::fails;
        c.append(p + " |n_rough - n_smooth| " + num(first, "%.3f") + " (" + num(1e-6 * st[0]) +
                 "-" + num(1e-6 * st[1]) + " MPa), " + num(last, "%.3f") + " (" +
                 num(1e-6 * st[st.size() - 2]) + "-" + num(1e-6 * st.back()) + " MPa)");
      }
    } else {
      c.numbers = "needs three stresses or more";
    }
  }
  {
    Conclusion &c = add("rlp_less_sensitive",
                        "the influence of roughness is less significant for RLP than for RDP");
    if (two_roughness && s.packings.count("rdp") && s.packings.count("rlp")) {
      const double d = fall(s, "rdp", low), l = fall(s, "rlp", low);
      c.verdict = l < d ? Verdict::holds : Verdict::fails;
      c.numbers =
          "G0 fall at " + num(1e-6 * low) + " MPa: rdp " + percent(d) + ", rlp " + percent(l);
    } else {
      c.numbers = "needs rdp and rlp";
    }
  }
  {
    Conclusion &c =
        add("e_changes_little",
            "the void ratio varies little with roughness (no void-ratio correction needed)");
    if (two_roughness) {
      c.verdict = Verdict::holds;
      double worst_ratio = 0;
      std::string worst;
      for (const auto &p : s.packings)
        for (double sigma : s.stresses) {
          const Row *a = s.at(p, *s.roughness.begin(), sigma),
                    *b = s.at(p, *s.roughness.rbegin(), sigma);
          const double g0_fall = fall(s, p, sigma);
          if (!a || !b || !(g0_fall > 0.02)) continue;
          const double correction =
              std::fabs(void_ratio_correction(b->e) / void_ratio_correction(a->e) - 1);
          if (correction / g0_fall >= worst_ratio)
            worst_ratio = correction / g0_fall,
            worst = p + " " + num(1e-6 * sigma) + " MPa: e " + num(a->e, "%.4f") + " -> " +
                    num(b->e, "%.4f") + ", F(e) changes " + percent(correction) +
                    " against a G0 fall of " + percent(g0_fall);
          if (correction >= 0.1 * g0_fall) c.verdict = Verdict::fails;
        }
      c.numbers = "largest relative to the G0 fall: " + worst;
    }
  }
  {
    Conclusion &c =
        add("fcc_matches_analytic", "for FCC a good match between DEM and the analytical model");
    if (s.packings.count("fcc")) {
      double worst = -1;
      const Row *w = nullptr;
      for (const auto &r : s.rows)
        if (r.packing == "fcc" && std::fabs(r.G0_analytic / r.G0 - 1) > worst)
          worst = std::fabs(r.G0_analytic / r.G0 - 1), w = &r;
      c.verdict = worst <= 0.05 ? Verdict::holds : Verdict::fails;
      c.numbers = "largest |G0_analytic / G0 - 1| " + percent(worst) + " (" + where(*w) + ")";
    } else {
      c.numbers = "needs fcc";
    }
  }
  {
    Conclusion &c = add("analytic_above_random",
                        "the analytical model overestimates G0 of random packings (homogeneity)");
    if (random) {
      c.verdict = Verdict::holds;
      double least = HUGE_VAL;
      const Row *w = nullptr;
      for (const auto &r : s.rows)
        if (r.packing != "fcc" && r.G0_analytic / r.G0 < least)
          least = r.G0_analytic / r.G0, w = &r;
      if (!(least > 1)) c.verdict = Verdict::fails;
      c.numbers = "smallest G0_analytic / G0 " + num(least, "%.3f") + " (" + where(*w) + ")";
    } else {
      c.numbers = "needs rdp or rlp";
    }
  }
  // Fig. 9's statements are made at S_q = 0.5 um (the smallest rough S_q of the paper)
  const double smallest_rough = s.roughness.count(0.5e-6) ? 0.5e-6 : 0.0;
  {
    Conclusion &c =
        add("fcc_below_N_T1", "every FCC contact is below N_T1 at the lowest stress (Fig. 9)");
    if (s.packings.count("fcc") && smallest_rough > 0 && !s.above.empty()) {
      double most = 0;
      for (const auto &[key, fraction] : s.above)
        if (key.first == "fcc") most = std::max(most, fraction);
      c.verdict = most == 0 ? Verdict::holds : Verdict::fails;
      c.numbers = "largest fraction above N_T1: " + percent(most);
    }
  }
  const auto fraction = [&](const std::string &p) {
    const auto it = s.above.find({p, smallest_rough});
    return it == s.above.end() ? NAN : it->second;
  };
  {
    Conclusion &c = add(
        "random_above_N_T1",
        "for random packings a significant proportion of contacts exceeds N_T1 at S_q = 0.5 um");
    if (random && smallest_rough > 0 && !s.above.empty()) {
      c.verdict = Verdict::holds;
      for (const char *p : {"rdp", "rlp"})
        if (s.packings.count(p)) {
          if (!(fraction(p) > 0.05)) c.verdict = Verdict::fails;
          c.append(std::string(p) + " " + percent(fraction(p)) + " above N_T1 (S_q " +
                   num(1e6 * smallest_rough) + " um)");
        }
    } else if (!random) {
      c.numbers = "needs rdp or rlp";
    }
  }
  {
    Conclusion &c =
        add("rlp_more_above_N_T1", "the proportion above N_T1 is higher for RLP than for RDP");
    if (s.packings.count("rdp") && s.packings.count("rlp") && smallest_rough > 0 &&
        !s.above.empty()) {
      c.verdict = fraction("rlp") > fraction("rdp") ? Verdict::holds : Verdict::fails;
      c.numbers = "rdp " + percent(fraction("rdp")) + ", rlp " + percent(fraction("rlp"));
    } else if (!(s.packings.count("rdp") && s.packings.count("rlp"))) {
      c.numbers = "needs rdp and rlp";
    }
  }
  for (auto &c : out)
    if (c.verdict == Verdict::untested && c.numbers.empty() &&
        c.id.find("N_T1") != std::string::npos && smallest_rough == 0)
      c.numbers = "needs S_q = 0.5 um (where the paper states it) and the force distribution";
  for (auto &c : out)
    if (c.verdict == Verdict::untested && c.numbers.empty())
      c.numbers = "the study has not what it needs (packings, S_q = 0 and a rough S_q, stresses)";
  return out;
}

int run(const Options &o) {
  const Study s(o.dir);
  const std::vector<Conclusion> all = conclude(s);
  const std::string path = o.out.empty() ? o.dir + "/conclusions.md" : o.out;
  FILE *md = std::fopen(path.c_str(), "w");
  if (!md) throw std::runtime_error("cannot write " + path);
  std::fprintf(md, "| conclusion of the paper | here | numbers | id |\n|---|---|---|---|\n");
  const char *word[] = {"holds", "DOES NOT HOLD", "not tested"};
  for (const auto &c : all) {
    std::fprintf(md, "| %s | %s | %s | `%s` |\n", c.paper.c_str(),
                 word[static_cast<int>(c.verdict)], c.numbers.c_str(), c.id.c_str());
    std::printf("%-24s %-13s %s\n", c.id.c_str(), word[static_cast<int>(c.verdict)],
                c.numbers.c_str());
  }
  std::fclose(md);
  int missing = 0;
  std::stringstream ids(o.expect);
  for (std::string id; std::getline(ids, id, ',');) {
    if (id.empty()) continue;
    const auto it =
        std::find_if(all.begin(), all.end(), [&](const Conclusion &c) { return c.id == id; });
    if (it == all.end()) throw tool::UsageError("--expect: no conclusion '" + id + "'");
    if (it->verdict != Verdict::holds) {
      std::printf("expected to hold: %s (%s)\n", id.c_str(), word[static_cast<int>(it->verdict)]);
      ++missing;
    }
  }
  return missing ? 4 : 0;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "study-conclusions: each conclusion of the paper held against a finished study (DIR/g0.csv,\n"
      "DIR/g0.fits.csv, DIR/forces.fractions.csv): DIR/conclusions.md, a line each"};
  app.name("study-conclusions");
  Options o;
  app.add_option("--dir", o.dir, "the study's folder")->required();
  app.add_option("--out", o.out, "the Markdown table (default DIR/conclusions.md)");
  app.add_option("--expect", o.expect, "ids that must hold (comma-separated): exit 4 otherwise");
  return tool::run(app, argc, argv, [&] { return run(o); });
}
