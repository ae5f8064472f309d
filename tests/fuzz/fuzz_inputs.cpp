// fuzz-inputs: seeded corruption of the files the tools read, run through the real tools. Each case
// copies its inputs into a scratch folder, runs the tool once on the intact copy (the baseline), then
// many times on one corrupted input each: a truncation, a byte replaced by a letter or binary junk, a
// line deleted or duplicated, a number replaced by nan, inf, 1e999 or +-1e308, a line of junk. Every
// outcome is classified:
//   crash   the tool ended on a signal                              (always a failure)
//   hang    the tool ran past the time limit                        (always a failure)
//   refused the tool exited 1 or 2 (bad input)                      (the corruption was caught)
//   benign  the same result (and exit status) as the baseline      (e.g. a comment was hit)
//   silent  exit 0 or 3 (a result, or a result without an answer) and another result
//           than the baseline                                       (a corruption passed as a result)
// and the program exits 1 unless there is no crash, hang or silent change.
//   fuzz-inputs --build DIR --work DIR --state PREFIX --wave PREFIX --study FILE [--seed N] [--per-case N]
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

extern char **environ;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path &p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
void spit(const fs::path &p, const std::string &text) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f << text;
}

struct Outcome {
  enum Kind { refused, benign, silent, crash, hang } kind = refused;
  std::string result;  // what the tool produced (its result files), for the comparison
};

// Runs argv in dir with stdout/stderr to dir/out.txt; kills it after `limit` seconds.
int run(const std::vector<std::string> &argv, const fs::path &dir, double limit, bool &timed_out, int &signal_number) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string out = (dir / "out.txt").string();
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char *> args;
  for (const auto &a : argv) args.push_back(const_cast<char *>(a.c_str()));
  args.push_back(nullptr);
  const fs::path here = fs::current_path();
  fs::current_path(dir);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  fs::current_path(here);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw std::runtime_error("cannot run " + argv[0]);
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  timed_out = false;
  signal_number = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > limit) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      timed_out = true;
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFSIGNALED(status)) {
    signal_number = WTERMSIG(status);
    return -1;
  }
  return WEXITSTATUS(status);
}

struct Case {
  std::string name;
  std::vector<std::string> inputs;   // file names (in the scratch folder) that may be corrupted
  std::vector<std::string> argv;     // the command, run in the scratch folder
  std::vector<std::string> results;  // files whose content is the result (besides the exit status)
};

// One corruption of `text`; its name for the report.
std::string corrupt(std::string &text, std::mt19937_64 &rng) {
  std::uniform_int_distribution<int> pick(0, 5);
  const auto at = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n ? n - 1 : 0)(rng); };
  // line boundaries
  std::vector<std::size_t> starts{0};
  for (std::size_t i = 0; i + 1 < text.size(); ++i)
    if (text[i] == '\n') starts.push_back(i + 1);
  const auto line_span = [&](std::size_t k) {
    const std::size_t b = starts[k], e = k + 1 < starts.size() ? starts[k + 1] : text.size();
    return std::make_pair(b, e);
  };
  switch (pick(rng)) {
    case 0: {  // truncation
      const std::size_t n = at(text.size());
      text.resize(n);
      return "truncated at byte " + std::to_string(n);
    }
    case 1: {  // a byte replaced by a letter that makes no number, or by junk
      const char junk[] = {'g', 'q', 'Z', '#', '@', '!', '\0', '\xff', '\x01'};
      const std::size_t n = at(text.size());
      text[n] = junk[at(sizeof junk)];
      return "byte " + std::to_string(n) + " replaced";
    }
    case 2: {  // a line deleted
      const auto [b, e] = line_span(at(starts.size()));
      text.erase(b, e - b);
      return "a line deleted at byte " + std::to_string(b);
    }
    case 3: {  // a line duplicated
      const auto [b, e] = line_span(at(starts.size()));
      std::string line = text.substr(b, e - b);
      if (line.empty() || line.back() != '\n') line += '\n';
      text.insert(b, line);
      return "a line duplicated at byte " + std::to_string(b);
    }
    case 4: {  // a number replaced by an impossible one
      const char *tokens[] = {"nan", "inf", "-inf", "1e999", "1e308", "-1e308"};
      std::vector<std::pair<std::size_t, std::size_t>> numbers;
      for (std::size_t i = 0; i < text.size();) {
        if ((text[i] >= '0' && text[i] <= '9') && (i == 0 || text[i - 1] == ' ' || text[i - 1] == ',' || text[i - 1] == '\n' || text[i - 1] == '=')) {
          std::size_t j = i;
          while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '.' || text[j] == '-' || text[j] == '+')) ++j;
          numbers.push_back({i, j});
          i = j;
        } else {
          ++i;
        }
      }
      if (numbers.empty()) return "no number to replace";
      const auto [b, e] = numbers[at(numbers.size())];
      const std::string t = tokens[at(6)];
      text.replace(b, e - b, t);
      return "a number at byte " + std::to_string(b) + " replaced by " + t;
    }
    default: {  // a line of binary junk
      const auto [b, e] = line_span(at(starts.size()));
      (void)e;
      text.insert(b, std::string("\x7f\x45\x4c\x46\x02\x01\x00\xff junk\n", 14));
      return "a junk line inserted at byte " + std::to_string(b);
    }
  }
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{"fuzz-inputs: seeded corruption of the tools' input files, run through the real tools"};
  std::string build, work, state, wave, study;
  unsigned long seed = 20261216;
  int per_case = 40;
  double limit = 30;
  app.add_option("--build", build, "build folder with the tools")->required();
  app.add_option("--work", work, "scratch folder (emptied)")->required();
  app.add_option("--state", state, "prefix of a saved FCC state with its manifest")->required();
  app.add_option("--wave", wave, "prefix of a wave run with VTK snapshots")->required();
  app.add_option("--study", study, "a study file")->required();
  std::string energy, finished;
  app.add_option("--energy", energy, "prefix of a wave run with an energy record")->required();
  app.add_option("--finished", finished, "folder of a finished study (results.csv, study.toml)")
      ->required();
  app.add_option("--seed", seed, "random seed");
  app.add_option("--per-case", per_case, "corruptions per case");
  app.add_option("--limit", limit, "seconds before a run counts as a hang");
  CLI11_PARSE(app, argc, argv);

  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path base = fs::path(work) / "intact";
  fs::create_directories(base);
  // the inputs, under short names
  std::vector<std::string> files;
  for (const char *s : {".atoms.dump", ".contacts.dump", ".walls.txt", ".summary.csv", ".manifest.toml", ".forces.csv"}) {
    fs::copy_file(state + s, base / ("s" + std::string(s)));
    files.push_back("s" + std::string(s));
  }
  for (const char *s : {".wave.txt", ".walls.txt", ".line.dump"}) {
    fs::copy_file(wave + s, base / ("w" + std::string(s)));
    files.push_back("w" + std::string(s));
  }
  std::vector<std::string> snapshots;
  for (const auto &e : fs::directory_iterator(fs::path(wave).parent_path())) {
    const std::string n = e.path().filename().string(), stem = fs::path(wave).filename().string() + "_";
    if (n.rfind(stem, 0) == 0 && e.path().extension() == ".vtu" && n.find("boundingBox") == std::string::npos) {
      const std::string to = "w_" + n.substr(stem.size());
      fs::copy_file(e.path(), base / to);
      snapshots.push_back(to);
    }
  }
  if (snapshots.empty()) throw std::runtime_error(wave + ": no VTK snapshots");
  fs::copy_file(study, base / "study.toml");
  for (const char *s : {".wave.txt", ".walls.txt", ".energy_atoms.dump", ".energy_pairs.dump", ".energy_walls.dump"})
    fs::copy_file(energy + s, base / ("e" + std::string(s)));
  fs::copy_file(finished + "/results.csv", base / "results.csv");
  fs::copy_file(finished + "/study.toml", base / "finished.toml");
  fs::copy_file(wave + ".wave.txt", base / "r.wave.txt");  // the reference of the signal difference
  fs::copy_file(wave + ".walls.txt", base / "r.walls.txt");

  const std::string b = build + "/";
  std::vector<Case> cases = {
      {"packing-state", {"s.atoms.dump", "s.contacts.dump", "s.walls.txt"}, {b + "packing-state", "--state", "s", "--summary", "out.csv", "--forces", "f.csv"}, {"out.csv", "f.csv"}},
      {"critical-timestep", {"s.atoms.dump", "s.contacts.dump", "s.walls.txt", "s.manifest.toml"}, {b + "critical-timestep", "--state", "s"}, {"omega"}},
      {"wave-plan", {"s.atoms.dump", "s.walls.txt", "s.summary.csv", "s.manifest.toml"}, {b + "wave-plan", "--state", "s"}, {"stdout"}},
      {"wave-velocity", {"w.wave.txt", "w.walls.txt", "w.line.dump"}, {b + "wave-velocity", "--run", "w", "--no-plot"}, {"w.velocity.csv"}},
      {"wave-spectrum", {"w.wave.txt", "w.walls.txt"}, {b + "wave-spectrum", "--run", "w", "--no-plot"}, {"w.cutoff.csv", "w.spectrum.csv"}},
      {"wave-signal-difference", {"w.wave.txt", "w.walls.txt"}, {b + "wave-signal-difference", "--reference", "r", "--run", "w"}, {"stdout"}},
      {"vtk-series", {"w.wave.txt", snapshots.front(), snapshots.back()}, {b + "vtk-series", "--run", "w"}, {"w.pvd"}},
      {"study-plan check", {"study.toml"}, {b + "study-plan", "check", "study.toml"}, {"stdout"}},
      {"wave-energy", {"e.wave.txt", "e.walls.txt", "e.energy_atoms.dump", "e.energy_pairs.dump", "e.energy_walls.dump"}, {b + "wave-energy", "--run", "e", "--csv", "balance.csv"}, {"stdout", "balance.csv"}},
      {"force-distribution", {"s.forces.csv", "s.summary.csv", "s.manifest.toml"}, {b + "force-distribution", "--states", "s", "--labels", "fcc", "--S_q", "5e-7 1e-6", "--out", "fd", "--no-plot"}, {"fd.csv", "fd.fractions.csv"}},
      {"g0-table", {"results.csv", "finished.toml"}, {b + "g0-table", "--results", "results.csv", "--study", "finished.toml", "--out", "g0", "--no-plot"}, {"g0.csv", "g0.fits.csv"}},
  };

  std::mt19937_64 rng(seed);
  std::map<std::string, std::map<int, int>> counts;
  int failures = 0, total = 0;
  const char *kind_name[] = {"refused", "benign", "silent", "CRASH", "HANG"};
  for (const auto &c : cases) {
    // the baseline on the intact copy
    const fs::path dir = fs::path(work) / "run";
    const auto fresh = [&] {
      fs::remove_all(dir);
      fs::copy(base, dir);
    };
    const auto result_of = [&](int status) {
      std::string r = "exit " + std::to_string(status) + "\n";
      for (const auto &f : c.results) {
        if (f == "stdout") r += slurp(dir / "out.txt");
        else if (f == "omega") {  // critical-timestep: the eigenfrequency line, not its timing
          std::istringstream lines(slurp(dir / "out.txt"));
          for (std::string l; std::getline(lines, l);)
            if (l.find("omega_max") != std::string::npos) r += l;
        } else r += slurp(dir / f);
      }
      return r;
    };
    fresh();
    bool timed_out = false;
    int sig = 0;
    const int status0 = run(c.argv, dir, limit, timed_out, sig);
    if (status0 != 0 && status0 != 3) {
      std::printf("%s: the intact inputs fail (exit %d): %s\n", c.name.c_str(), status0, slurp(dir / "out.txt").c_str());
      return 1;
    }
    const std::string baseline = result_of(status0);
    for (int k = 0; k < per_case; ++k) {
      fresh();
      const std::string victim = c.inputs[std::uniform_int_distribution<std::size_t>(0, c.inputs.size() - 1)(rng)];
      std::string text = slurp(dir / victim);
      const std::string what = corrupt(text, rng);
      spit(dir / victim, text);
      const int status = run(c.argv, dir, limit, timed_out, sig);
      Outcome::Kind kind = timed_out ? Outcome::hang : sig ? Outcome::crash : (status == 1 || status == 2) ? Outcome::refused
                         : result_of(status) == baseline ? Outcome::benign : Outcome::silent;
      ++counts[c.name][kind];
      ++total;
      if (kind == Outcome::silent || kind == Outcome::crash || kind == Outcome::hang) {
        ++failures;
        std::printf("%s: %s (%s of %s)%s\n", c.name.c_str(), kind_name[kind], what.c_str(), victim.c_str(),
                    sig ? (" signal " + std::to_string(sig)).c_str() : "");
        const fs::path keep = fs::path(work) / ("failure_" + std::to_string(failures));
        fs::copy(dir, keep);
      }
    }
  }
  std::printf("fuzz-inputs (seed %lu): %d corrupted inputs over %zu tools\n", seed, total, cases.size());
  int crashes = 0, hangs = 0, silent = 0;
  for (const auto &[name, by] : counts) {
    std::printf("  %-24s", name.c_str());
    for (int k = 0; k < 5; ++k) std::printf(" %s %3d", kind_name[k], by.count(k) ? by.at(k) : 0);
    std::printf("\n");
    crashes += by.count(Outcome::crash) ? by.at(Outcome::crash) : 0;
    hangs += by.count(Outcome::hang) ? by.at(Outcome::hang) : 0;
    silent += by.count(Outcome::silent) ? by.at(Outcome::silent) : 0;
  }
  std::printf("crashes %d, hangs %d, silent changes %d\n", crashes, hangs, silent);
  return failures == 0 ? 0 : 1;
}
