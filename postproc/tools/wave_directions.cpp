// wave-directions: the waves of every kind through each state of one or more studies (wave.kind a
// list: S along z polarised in x, S_y polarised in y, P), in one table with the state's principal
// stresses, and the stress exponents of V_S (wave/stress_exponents.h) per packing and S_q over all
// the studies given: with one ratio pair n = a + b + c and b - c, with two or more a, b and c apart.
// Writes OUT.csv and OUT.md (default: the first DIR/directions); a study of one kind has no
// directions: earlier outputs are removed and nothing is written. --check-n and --check-b-minus-c
// hold every P-P fit's exponents within a range (exit 1 outside, or when they are undetermined).
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "common/csv_reader.h"
#include "common/tool.h"
#include "packing/stress_state.h"
#include "study/jobs.h"
#include "study/manifest.h"
#include "wave/stress_exponents.h"
#include "wave/velocity_record.h"

using wave::cell;

int main(int argc, char **argv) {
  CLI::App app{"wave-directions: V_S polarised in x and y and V_P along z, and V_S's stress exponents"};
  app.name("wave-directions");
  std::vector<std::string> dirs;
  std::string out;
  app.add_option("--dir", dirs, "study folders (each with its study.toml); the fit spans them all")
      ->required();
  app.add_option("--out", out, "prefix of the table (default: the first DIR/directions)");
  std::vector<double> check_n, check_b_minus_c;
  app.add_option("--check-n", check_n, "LO HI: every P-P fit's n = a + b + c within [LO, HI]")
      ->expected(2);
  app.add_option("--check-b-minus-c", check_b_minus_c, "LO HI: every P-P fit's b - c within [LO, HI]")
      ->expected(2);
  return tool::run(app, argc, argv, [&] {
    if (out.empty()) out = dirs.front() + "/directions";
    for (const char *tail : {".csv", ".md"}) std::remove((out + tail).c_str());
    struct Key {
      std::string packing, S_q;
      bool operator<(const Key &o) const {
        return packing != o.packing ? packing < o.packing : S_q < o.S_q;
      }
    };
    std::map<Key, std::vector<wave::ShearWave>> pp, dl;
    std::string rows;
    bool any = false;
    for (const std::string &dir : dirs) {
      const study::Study s = study::read_study(dir + "/study.toml");
      if (s.wave_kinds.size() < 2 && dirs.size() == 1) {
        std::printf("wave-directions: %s runs one wave kind, no directions\n", dir.c_str());
        return 0;
      }
      for (const study::Job &j : study::jobs_of(s, dir)) {
        // the 1 kPa start of a random path is isotropic; every listed stress is above it
        const auto sigma = packing::principal_stresses(j.sigma_Pa, s.ratios);
        std::vector<std::pair<std::string, std::string>> waves{{s.wave_kind, j.wave}};
        waves.insert(waves.end(), j.kinds.begin(), j.kinds.end());
        for (const auto &[kind, prefix] : waves) {
          study::read_manifest(prefix);  // finished, or an error naming it
          const csv::Table velocity(prefix + ".velocity.csv");
          const double v_pp = wave::velocity_of(velocity, "p-p"),
                       v_dl = wave::velocity_of(velocity, "dl-dt");
          rows += j.packing + "," + j.S_q + "," + j.sigma + "," + cell(sigma[0], "%.10g") + "," +
                  cell(sigma[1], "%.10g") + "," + cell(sigma[2], "%.10g") + "," + kind + "," +
                  cell(v_pp) + "," + cell(v_dl) + "," + dir + "\n";
          any = true;
          if (kind == "P") continue;
          const bool x = kind == "S";
          const Key key{j.packing, j.S_q};
          const auto add = [&](auto &set, double V) {
            if (std::isfinite(V))
              set[key].push_back({sigma[2], x ? sigma[0] : sigma[1], x ? sigma[1] : sigma[0], V});
          };
          add(pp, v_pp);
          add(dl, v_dl);
        }
      }
    }
    if (!any) return 0;
    bool ok = true;
    const auto hold = [&](const char *what, double v, const std::vector<double> &range,
                          const Key &key) {
      if (range.empty()) return;
      const bool good = std::isfinite(v) && v >= range[0] && v <= range[1];
      std::printf("wave-directions: %s S_q %s: %s = %s, expected within [%g, %g]%s\n",
                  key.packing.c_str(), key.S_q.c_str(), what, cell(v, "%.4f").c_str(), range[0],
                  range[1], good ? "" : "  OUTSIDE");
      ok = ok && good;
    };
    FILE *f = std::fopen((out + ".csv").c_str(), "w");
    FILE *md = std::fopen((out + ".md").c_str(), "w");
    if (!f || !md) throw std::runtime_error("cannot write " + out + ".csv");
    std::fprintf(f, "packing,S_q,sigma,sigma_x,sigma_y,sigma_z,kind,V_pp,V_dl,study\n%s", rows.c_str());
    std::fclose(f);
    std::fprintf(md,
                 "V_S = C sigma_z^a sigma_p^b sigma_o^c (Roesler 1979) fitted to ln V of the S-waves: "
                 "a the propagation (z), b the polarisation, c the out-of-plane stress exponent; n = "
                 "a + b + c. One ratio pair gives n and b - c only (docs/anisotropic_stress.md).\n\n"
                 "| packing | S_q [um] | method | waves | n = a + b + c | b - c | a | b | c | RMS of ln V |\n"
                 "|---|---|---|---|---|---|---|---|---|---|\n");
    for (const auto &[name, set] : {std::pair<const char *, decltype(pp) &>{"P-P", pp}, {"dL/dt", dl}})
      for (const auto &[key, w] : set) {
        const wave::StressExponents e = wave::fit_stress_exponents(w);
        std::fprintf(md, "| %s | %s | %s | %d | %s | %s | %s | %s | %s | %s |\n", key.packing.c_str(),
                     cell(std::strtod(key.S_q.c_str(), nullptr) * 1e6, "%.3g").c_str(), name,
                     e.waves, cell(e.n, "%.4f").c_str(), cell(e.b_minus_c, "%.4f").c_str(),
                     cell(e.a, "%.4f").c_str(), cell(e.b, "%.4f").c_str(), cell(e.c, "%.4f").c_str(),
                     cell(e.rms, "%.2g").c_str());
        std::printf("wave-directions: %s S_q %s %s: %d waves, n = %s, b - c = %s, a = %s, b = %s, c = %s\n",
                    key.packing.c_str(), key.S_q.c_str(), name, e.waves, cell(e.n, "%.4f").c_str(),
                    cell(e.b_minus_c, "%.4f").c_str(), cell(e.a, "%.4f").c_str(),
                    cell(e.b, "%.4f").c_str(), cell(e.c, "%.4f").c_str());
        if (std::string(name) == "P-P") {
          hold("n", e.n, check_n, key);
          hold("b - c", e.b_minus_c, check_b_minus_c, key);
        }
      }
    std::fprintf(md, "\n| packing | S_q [um] | p' [MPa] | sigma_x | sigma_y | sigma_z [MPa] | kind | V P-P | V dL/dt [m/s] |\n"
                     "|---|---|---|---|---|---|---|---|---|\n");
    {
      const csv::Table t(out + ".csv");
      for (std::size_t r = 0; r < t.rows(); ++r)
        std::fprintf(md, "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", t.text(r, "packing").c_str(),
                     cell(t.number(r, "S_q") * 1e6, "%.3g").c_str(),
                     cell(t.number(r, "sigma") * 1e-6, "%.4g").c_str(),
                     cell(t.number(r, "sigma_x") * 1e-6, "%.4g").c_str(),
                     cell(t.number(r, "sigma_y") * 1e-6, "%.4g").c_str(),
                     cell(t.number(r, "sigma_z") * 1e-6, "%.4g").c_str(), t.text(r, "kind").c_str(),
                     t.text(r, "V_pp").c_str(), t.text(r, "V_dl").c_str());
    }
    std::fclose(md);
    return ok ? 0 : 1;
  });
}
