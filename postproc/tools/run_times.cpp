// run-times: where the wall time of a study went, from the LIGGGHTS logs its parts left (benchmark,
// not a test). Per part (an FCC state, a stage of a random path, a wave): the span from LIGGGHTS'
// first "Setting up run at" to its last "finish time" (the wall time inside LIGGGHTS, set-up
// included), the loop time and steps of every run, particle-steps per second, and the split of the
// last run that printed one (pair forces, neighbour lists, communication, output, other). Parts not
// made yet are listed as missing. Writes OUT.csv and OUT.md and prints the table.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/liggghts_log.h"
#include "common/tool.h"
#include "study/jobs.h"
#include "study/study_file.h"

namespace fs = std::filesystem;

namespace {

struct Part {
  std::string packing, S_q, kind, name, log;
  bool found = false;
  double loop_s = 0, span_s = 0, steps = 0, atoms = 0;
  int procs = 0, runs = 0;
  std::map<std::string, double> split;  // Pair, Neigh, Comm, Outpt, Other [% of the loop]
};

// "Wed Dec 16 18:38:15 2026" -> seconds (the machine's clock; only differences are used)
double clock_of(const std::string &text) {
  std::tm tm{};
  std::istringstream in(text);
  in >> std::get_time(&tm, "%a %b %d %H:%M:%S %Y");
  if (in.fail()) return -1;
  tm.tm_isdst = -1;
  return static_cast<double>(std::mktime(&tm));
}

void read_log(Part &p) {
  std::ifstream in(p.log);
  if (!in) return;
  p.found = true;
  double first = -1, last = -1;
  long number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.rfind("Setting up run at ", 0) == 0 && first < 0) first = clock_of(line.substr(18));
    if (liggghts_log::is_loop_line(line)) {
      const liggghts_log::Loop l =
          liggghts_log::parse_loop(line, p.log + ":" + std::to_string(number));
      p.loop_s += l.seconds;
      p.procs = l.procs;
      p.steps += l.steps;
      p.atoms = l.atoms;
      ++p.runs;
      if (!l.finish.empty()) last = clock_of(l.finish);
    }
    std::string key;
    double seconds = 0, percent = 0;
    if (liggghts_log::parse_split(line, key, seconds, percent)) p.split[key] = percent;
  }
  if (first >= 0 && last >= first) p.span_s = last - first;
}

// the logs of one preparation: FCC states share a folder (one log per state of this S_q), a random
// path has a folder of its own (one log per stage)
std::vector<Part> preparation_parts(const study::Job &j) {
  std::vector<Part> parts;
  if (!fs::is_directory(j.folder)) return parts;
  const std::string stem = j.packing == "fcc" ? "fcc_Sq" + j.S_q + "_" : j.packing + "_sigma";
  for (const auto &e : fs::directory_iterator(j.folder)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(stem, 0) != 0 || e.path().extension() != ".log") continue;
    Part p;
    p.packing = j.packing, p.S_q = j.S_q, p.kind = j.packing == "fcc" ? "state" : "stage";
    p.name = n.substr(0, n.size() - 4), p.log = e.path().string();
    read_log(p);
    parts.push_back(p);
  }
  std::sort(parts.begin(), parts.end(),
            [](const Part &a, const Part &b) { return a.name < b.name; });
  return parts;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{"run-times: where a study's wall time went, from its LIGGGHTS logs (a benchmark)"};
  app.name("run-times");
  std::string study_path, dir, out;
  app.add_option("--study", study_path, "the study file (DIR/study.toml)")->required();
  app.add_option("--dir", dir, "the study's folder")->required();
  app.add_option("--out", out, "output prefix (default DIR/times)");
  return tool::run(app, argc, argv, [&] {
    const study::Study s = study::read_study(study_path);
    if (out.empty()) out = dir + "/times";
    std::vector<Part> parts;
    const std::vector<study::Job> jobs = study::jobs_of(s, dir);
    for (const auto &j : jobs)
      if (j.sigma_Pa == s.stresses.front())
        for (const Part &p : preparation_parts(j)) parts.push_back(p);
    for (const auto &j : jobs) {
      Part p;
      p.packing = j.packing, p.S_q = j.S_q, p.kind = "wave";
      p.name = fs::path(j.wave).filename().string(), p.log = j.wave + ".log";
      read_log(p);
      parts.push_back(p);
    }
    std::ofstream csv(out + ".csv");
    std::string md;  // written to OUT.md and printed
    csv << "packing,S_q,kind,part,found,procs,runs,steps,atoms,loop_s,span_s,particle_steps_per_s,"
           "pair_pct,neigh_pct,comm_pct,output_pct,other_pct\n";
    md +=
        "| packing | S_q [m] | kind | part | steps | loop [s] | span [s] | particle-steps/s | pair "
        "% | comm % | other % |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::map<std::string, double> span_by, loop_by;
    double span_total = 0, loop_total = 0;
    int missing = 0;
    const auto pct = [](const Part &p, const char *k) {
      const auto it = p.split.find(k);
      char b[16];
      if (it == p.split.end()) return std::string();
      std::snprintf(b, sizeof b, "%.1f", it->second);
      return std::string(b);
    };
    for (const auto &p : parts) {
      if (!p.found) ++missing;
      const double rate = p.loop_s > 0 ? p.atoms * p.steps / p.loop_s : 0;
      char line[512];
      std::snprintf(line, sizeof line,
                    "%s,%s,%s,%s,%d,%d,%d,%.0f,%.0f,%.6g,%.6g,%.4g,%s,%s,%s,%s,%s\n",
                    p.packing.c_str(), p.S_q.c_str(), p.kind.c_str(), p.name.c_str(),
                    p.found ? 1 : 0, p.procs, p.runs, p.steps, p.atoms, p.loop_s, p.span_s, rate,
                    pct(p, "Pair").c_str(), pct(p, "Neigh").c_str(), pct(p, "Comm").c_str(),
                    pct(p, "Outpt").c_str(), pct(p, "Other").c_str());
      csv << line;
      if (p.found)
        std::snprintf(line, sizeof line,
                      "| %s | %s | %s | %s | %.0f | %.1f | %.0f | %.3g | %s | %s | %s |\n",
                      p.packing.c_str(), p.S_q.c_str(), p.kind.c_str(), p.name.c_str(), p.steps,
                      p.loop_s, p.span_s, rate, pct(p, "Pair").c_str(), pct(p, "Comm").c_str(),
                      pct(p, "Other").c_str());
      else
        std::snprintf(line, sizeof line, "| %s | %s | %s | %s | not run yet | | | | | | |\n",
                      p.packing.c_str(), p.S_q.c_str(), p.kind.c_str(), p.name.c_str());
      md += line;
      const std::string group = p.packing + (p.kind == "wave" ? " waves" : " preparation");
      span_by[group] += p.span_s;
      loop_by[group] += p.loop_s;
      span_total += p.span_s;
      loop_total += p.loop_s;
    }
    md += "\n| group | span [s] | loop [s] |\n|---|---|---|\n";
    for (const auto &[group, span] : span_by) {
      char line[160];
      std::snprintf(line, sizeof line, "| %s | %.0f | %.0f |\n", group.c_str(), span,
                    loop_by[group]);
      md += line;
    }
    char total[200];
    std::snprintf(total, sizeof total, "| all | %.0f (%.2f h) | %.0f |\n", span_total,
                  span_total / 3600, loop_total);
    md += total;
    std::ofstream md_file(out + ".md");
    md_file << md;
    if (!csv || !md_file)
      throw std::runtime_error("cannot write " + out + ".csv or " + out + ".md");
    std::fputs(md.c_str(), stdout);
    std::printf("run-times: %zu parts, %d not run yet; %s.csv, %s.md\n", parts.size(), missing,
                out.c_str(), out.c_str());
    return 0;
  });
}
