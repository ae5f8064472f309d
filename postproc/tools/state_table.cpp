// state-table: the saved states of a folder (PREFIX.summary.csv of packing-state,
// PREFIX.manifest.toml) as one CSV and a Markdown table like the paper's Tables 1-2: void ratio e
// and mean coordination number C_N (rattlers included, and without them) against sigma' and S_q,
// with the 12-contact fraction and the unbalanced-force ratio. Writes OUT.csv and OUT.md (one
// folder: DIR/states.csv and DIR/states.md) and prints the table.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include "common/csv_reader.h"
#include "common/tool.h"
#include "study/manifest.h"

namespace fs = std::filesystem;

int main(int argc, char **argv) {
  CLI::App app{"state-table: the saved states of a folder as a table like the paper's Tables 1-2"};
  app.name("state-table");
  std::vector<std::string> dirs;
  std::string out;
  app.add_option("dir", dirs,
                 "folders of saved states (PREFIX.summary.csv with PREFIX.manifest.toml)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--out", out, "output prefix (default: DIR/states for one folder)");
  return tool::run(app, argc, argv, [&] {
    struct Row {
      std::string packing;
      double S_q, sigma;
      std::string csv_header, csv_line;
      double mean_stress, e, C_N, C_N_free, f12, unbalanced;
    };
    std::vector<Row> rows;
    if (out.empty() && dirs.size() > 1)
      throw tool::UsageError("--out is needed with more than one folder");
    if (out.empty()) out = dirs.front() + "/states";
    std::vector<fs::path> files;
    std::vector<fs::path>
        seen;  // a folder named twice (FCC states of every S_q share one) counts once
    for (const auto &dir : dirs) {
      const fs::path canonical = fs::weakly_canonical(dir);
      if (std::find(seen.begin(), seen.end(), canonical) != seen.end()) continue;
      seen.push_back(canonical);
      const std::size_t before = files.size();
      for (const auto &entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.size() > 12 && name.compare(name.size() - 12, 12, ".summary.csv") == 0)
          files.push_back(entry.path());
      }
      if (files.size() == before)
        throw std::runtime_error(dir + ": no *.summary.csv (a folder of saved states?)");
    }
    std::sort(files.begin(), files.end());
    for (const auto &f : files) {
      const std::string prefix = f.string().substr(0, f.string().size() - 12);
      const toml::table manifest = study::read_manifest(prefix);
      const csv::Table t(f.string());
      Row r;
      r.packing = study::state_packing(manifest, prefix + ".manifest.toml");
      r.S_q = manifest["particles"]["roughness"].value_or(0.0);
      r.sigma = study::state_stress(manifest, prefix + ".manifest.toml");
      r.mean_stress =
          (t.number(0, "sigma_xx") + t.number(0, "sigma_yy") + t.number(0, "sigma_zz")) / 3;
      r.e = t.number(0, "void_ratio");
      r.C_N = t.number(0, "C_N");
      r.C_N_free = t.number(0, "C_N_without_rattlers");
      r.f12 = t.number(0, "fraction_12_contacts");
      r.unbalanced = t.number(0, "unbalanced_force_ratio");
      std::ifstream in(f);
      std::getline(in, r.csv_header);
      std::getline(in, r.csv_line);
      rows.push_back(r);
    }
    std::sort(rows.begin(), rows.end(), [](const Row &a, const Row &b) {
      return std::tie(a.packing, a.S_q, a.sigma) < std::tie(b.packing, b.S_q, b.sigma);
    });
    std::ofstream csv(out + ".csv"), md(out + ".md");
    csv << rows.front().csv_header << "\n";
    for (const auto &r : rows) csv << r.csv_line << "\n";
    std::string table =
        "| packing | S_q [m] | sigma' [Pa] | mean stress [Pa] | e | C_N | C_N (no rattlers) | 12 "
        "contacts [%] | unbalanced |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto &r : rows) {
      char line[300];
      std::snprintf(
          line, sizeof line, "| %s | %s | %s | %.0f | %.4f | %.3f | %.3f | %.2f | %.3g |\n",
          r.packing.c_str(), study::readable(r.S_q).c_str(), study::readable(r.sigma).c_str(),
          r.mean_stress, r.e, r.C_N, r.C_N_free, 100 * r.f12, r.unbalanced);
      table += line;
    }
    md << table;
    if (!csv || !md) throw std::runtime_error("cannot write " + out + ".csv or " + out + ".md");
    std::fputs(table.c_str(), stdout);
    return 0;
  });
}
