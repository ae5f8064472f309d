// bench-figures: the figures the benchmarks in bench/ print, computed from what their runs left (the
// scripts run LIGGGHTS and the tools; this reads the logs, clocks and records and does the
// arithmetic). Every timing quoted from repeats is a median (the machine is shared and noisy), every
// comparison a ratio to the stock model or to one rank. Subcommands:
//   contact-cost  per-step cost of each contact model of bench/contact_cost.sh's single LIGGGHTS run
//   scaling       1 against 2 MPI ranks on one wave (bench/mpi_scaling.sh)
//   fine-run      the end time of a run of N steps of the paper's step (bench/fcc_study_cost.sh)
//   fcc-cost      the paper-scale FCC study at the default step against the paper's 1e-9 s
//   path-cost     one random preparation path, stage by stage (bench/preparation_cost.sh)
// A clock file is the `key value` text the scripts write around a run: `start S` and `end S`, in
// seconds since the epoch (date +%s.%N).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "common/csv_reader.h"
#include "common/dump_reader.h"
#include "common/keyvalue.h"
#include "common/liggghts_log.h"
#include "common/sample_stats.h"
#include "common/strict.h"
#include "common/tool.h"
#include "wave/velocity_record.h"

namespace fs = std::filesystem;

namespace {

// The wall time between a clock file's `start` and `end` [s].
double wall_seconds(const std::string &clock) {
  const keyvalue::File f(clock);
  const double s = f.number("start"), e = f.number("end");
  if (!(e >= s)) throw std::runtime_error(clock + ": 'end' is before 'start'");
  return e - s;
}

// contact-cost: the log holds, per model and repeat, a line
//   BENCHMARK model=NORMAL+TANGENTIAL S_q=M repeat=R
// followed by exactly one run (its loop line). The first model named is the reference (stock).
int contact_cost(const std::string &log) {
  std::ifstream in = strict::open_complete<std::runtime_error>(log);
  std::vector<std::string> order;
  std::map<std::string, std::vector<double>> times;
  std::map<std::string, double> particle_steps;
  std::string open;  // the model whose run is awaited, and where it was named
  std::string opened_at;
  long number = 0;
  const auto word = [&](const std::string &line, const std::string &key) {
    const std::size_t at = line.find(" " + key);
    if (at == std::string::npos)
      throw std::runtime_error(log + ":" + std::to_string(number) + ": no '" + key + "' in the BENCHMARK line");
    const std::size_t from = at + 1 + key.size();
    return line.substr(from, line.find(' ', from) - from);
  };
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.rfind("BENCHMARK ", 0) == 0) {
      if (!open.empty())
        throw std::runtime_error(opened_at + ": the run of '" + open + "' has no loop line before the next BENCHMARK");
      open = word(line, "model=") + " S_q=" + word(line, "S_q=");
      opened_at = log + ":" + std::to_string(number);
      if (!times.count(open)) order.push_back(open);
    } else if (liggghts_log::is_loop_line(line) && !open.empty()) {
      const auto l = liggghts_log::parse_loop(line, log + ":" + std::to_string(number));
      if (!(l.seconds > 0)) throw std::runtime_error(log + ":" + std::to_string(number) + ": a loop time of 0 s");
      times[open].push_back(l.seconds);
      particle_steps[open] = l.atoms * l.steps;
      open.clear();
    }
  }
  if (!open.empty()) throw std::runtime_error(opened_at + ": the run of '" + open + "' has no loop line (cut?)");
  if (order.empty()) throw std::runtime_error(log + ": no BENCHMARK line (not the contact-cost deck's log?)");
  const double reference = sample_stats::median(times[order.front()], order.front());
  std::printf("%-30s %12s %18s %10s %8s\n", "model", "median [s]", "particle-steps/s", "ratio", "repeats");
  for (const auto &model : order) {
    const double t = sample_stats::median(times[model], model);
    std::printf("%-30s %12.4f %18.3e %10.3f %8zu\n", model.c_str(), t, particle_steps[model] / t,
                t / reference, times[model].size());
  }
  return 0;
}

// scaling: DIR/np{1,2}_{r}.log (the wave's LIGGGHTS log), .clock and (repeat 1) .velocity.csv.
int scaling(const std::string &dir, int repeats, const std::string &state) {
  std::map<int, double> loop, wall;
  for (int np : {1, 2}) {
    std::vector<double> loops, walls;
    for (int r = 1; r <= repeats; ++r) {
      const std::string run = dir + "/np" + std::to_string(np) + "_" + std::to_string(r);
      loops.push_back(liggghts_log::total_loop_seconds(run + ".log"));
      walls.push_back(wall_seconds(run + ".clock"));
    }
    loop[np] = sample_stats::median(loops, dir + ": the loop times of " + std::to_string(np) + " rank(s)");
    wall[np] = sample_stats::median(walls, dir + ": the wall times of " + std::to_string(np) + " rank(s)");
  }
  const auto frames = dump::read(state + ".atoms.dump");
  std::printf("%zu spheres, %d repeats: loop time median 1 rank %.4g s, 2 ranks %.4g s: speed-up %.2f\n",
              frames.front().atoms.size(), repeats, loop[1], loop[2], loop[1] / loop[2]);
  std::printf("  wall time of the whole run (planning, critical step, postprocessing): 1 rank %.4g s, "
              "2 ranks %.4g s: speed-up %.2f\n",
              wall[1], wall[2], wall[1] / wall[2]);
  std::printf("  V_S,P-P 1 rank %s, 2 ranks %s m/s\n",
              wave::cell(wave::velocity_of(dir + "/np1_1", "p-p")).c_str(),
              wave::cell(wave::velocity_of(dir + "/np2_1", "p-p")).c_str());
  return 0;
}

// the wave runs of a study folder, by name (PREFIX.log; not the .log.screen copies)
std::vector<std::string> wave_prefixes(const std::string &waves) {
  if (!fs::is_directory(waves)) throw std::runtime_error(waves + ": no such folder (the study did not run?)");
  std::vector<std::string> prefixes;
  for (const auto &e : fs::directory_iterator(waves))
    if (e.path().extension() == ".log") prefixes.push_back((e.path().parent_path() / e.path().stem()).string());
  std::sort(prefixes.begin(), prefixes.end());
  if (prefixes.empty()) throw std::runtime_error(waves + ": no wave logs");
  return prefixes;
}

// fcc-cost: OUT/study (the default-step study, its wall time in OUT/study.clock), OUT/rate.log (MEASURE
// steps of the smoothest 0.1 MPa state at the fine step): the steps every wave would need at the fine
// step (OUT/extrapolation.csv), their loop time at the measured rate, and the ratios.
int fcc_cost(const std::string &out, long measure, double fine_dt) {
  const double default_s = wall_seconds(out + "/study.clock");
  const auto prefixes = wave_prefixes(out + "/study/waves");
  std::ofstream csv(out + "/extrapolation.csv");
  csv << "wave,dt_default,steps_default,steps_at_fine_dt\n";
  double fine_steps = 0, loop_default = 0;
  for (const auto &w : prefixes) {
    const keyvalue::File plan(w + ".wave.txt");
    const double dt = plan.number("dt"), t_end = plan.number("t_end");
    const long steps = std::lround(t_end / dt), fine = std::lround(t_end / fine_dt);  // counts of steps
    csv << fs::path(w).filename().string() << "," << wave::cell(dt) << "," << steps << "," << fine << "\n";
    fine_steps += static_cast<double>(fine);
    loop_default += liggghts_log::total_loop_seconds(w + ".log");
  }
  if (!csv) throw std::runtime_error("cannot write " + out + "/extrapolation.csv");
  const double rate_loop = liggghts_log::total_loop_seconds(out + "/rate.log");
  if (!(rate_loop > 0)) throw std::runtime_error(out + "/rate.log: no loop time (the rate run did not run?)");
  const double rate = static_cast<double>(measure) / rate_loop, fine_s = fine_steps / rate;
  std::printf("paper-scale FCC study, %zu waves: default step %.1f s wall (LIGGGHTS loops %.1f s, "
              "preparation and postprocessing included)\n",
              prefixes.size(), default_s, loop_default);
  std::printf("at %g s: %.1f steps/s measured over %ld steps -> %.0f s of LIGGGHTS loops extrapolated\n",
              fine_dt, rate, measure, fine_s);
  std::printf("ratio %g s / default: %.0f x (wall of the whole default study), %.0f x (loops only)\n",
              fine_dt, fine_s / default_s, fine_s / loop_default);
  return 0;
}

// path-cost: per stage log (in the order given) the servo updates, steps, loop time, its split over
// the runs that print one, and particle-steps per second; then the path's totals, the stages' wall
// times from prepare-random.sh's own lines ("stage took S s") and this invocation's clock.
int path_cost(const std::vector<std::string> &logs, double spheres, const std::string &prepare_txt,
              const std::string &clock) {
  std::printf("%-24s %8s %10s %10s %8s %7s %7s %12s\n", "stage", "updates", "steps", "loop_s", "pair_%",
              "neigh_%", "comm_%", "particle-st/s");
  double path_loop = 0;
  for (const auto &log : logs) {
    std::ifstream in(log);
    if (!in) throw std::runtime_error(log + ": cannot read the stage's log");
    long updates = 0, number = 0;
    double loop = 0, steps = 0, last = 0, split_loop = 0;
    std::map<std::string, double> split;
    for (std::string line; std::getline(in, line);) {
      ++number;
      const std::string where = log + ":" + std::to_string(number);
      if (line.rfind("servo update ", 0) == 0) {
        long u = 0;
        const std::string token = line.substr(13, line.find(':') - 13);
        if (!strict::parse_long(token, u))
          throw std::runtime_error(where + ": '" + strict::printable(token) + "' is not a servo update number");
        updates = u;
      } else if (liggghts_log::is_loop_line(line)) {
        const auto l = liggghts_log::parse_loop(line, where);
        loop += l.seconds, steps += l.steps, last = l.seconds;
      } else {
        std::string key;
        double seconds = 0, percent = 0;
        if (liggghts_log::parse_split(line, key, seconds, percent)) {
          split[key] += seconds;
          if (key == "Pair") split_loop += last;  // the loop this split belongs to
        }
      }
    }
    path_loop += loop;
    if (!(loop > 0)) continue;  // a stage not run yet
    const auto share = [&](const char *k) { return split_loop > 0 ? 100 * split[k] / split_loop : NAN; };
    std::printf("%-24s %8ld %10.0f %10.1f %8.1f %7.1f %7.1f %12.4g\n", fs::path(log).stem().string().c_str(),
                updates, steps, loop, share("Pair"), share("Neigh"), share("Comm"), spheres * steps / loop);
  }
  std::printf("LIGGGHTS loop time of the path: %.0f s = %.2f h\n", path_loop, path_loop / 3600);
  if (!prepare_txt.empty() && fs::exists(prepare_txt)) {
    std::ifstream in(prepare_txt);
    double wall = 0;
    int stages = 0;
    long number = 0;
    for (std::string line; std::getline(in, line);) {
      ++number;
      if (line.find("stage took ") == std::string::npos) continue;
      wall += liggghts_log::number_after(line, "stage took ", prepare_txt + ":" + std::to_string(number));
      ++stages;
    }
    if (stages)
      std::printf("wall time of the stages run here (scripts included): %.0f s = %.2f h over %d stages\n",
                  wall, wall / 3600, stages);
  }
  if (!clock.empty() && fs::exists(clock)) std::printf("wall %.0f s this invocation\n", wall_seconds(clock));
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{"bench-figures: the figures of the benchmarks in bench/ (medians, ratios, rates) from "
               "the logs, clocks and records their runs left"};
  app.name("bench-figures");
  app.require_subcommand(1);
  std::string log, dir, state, prepare_txt, clock;
  int repeats = 3;
  long measure = 20000;
  double fine_dt = 1e-9, spheres = 0;
  std::vector<std::string> logs;
  CLI::App *cc = app.add_subcommand("contact-cost", "median loop time per contact model and its ratio to the first (stock)");
  cc->add_option("--log", log, "the LIGGGHTS log of decks/tests/benchmark_contact_cost.liggghts")->required();
  CLI::App *sc = app.add_subcommand("scaling", "1 against 2 ranks: median loop and wall times, speed-ups, V_S,P-P");
  sc->add_option("--dir", dir, "the runs' folder (np1_1 ... np2_R: .log, .clock, .velocity.csv)")->required();
  sc->add_option("--repeats", repeats, "repeats per rank count")->check(CLI::Range(1, 1000));
  sc->add_option("--state", state, "the saved state the wave ran through (its sphere count)")->required();
  const auto add_fine = [&](CLI::App *c) {
    c->add_option("--measure", measure, "steps of the rate run")->check(CLI::Range(1L, 1000000000L));
    c->add_option("--fine-dt", fine_dt, "the fine time step [s] (the paper's: 1e-9 s)")->check(CLI::Range(1e-15, 1e-3));
  };
  CLI::App *fr = app.add_subcommand("fine-run", "the end time [s] of MEASURE steps of FINE_DT (the rate run's t_end)");
  add_fine(fr);
  CLI::App *fc = app.add_subcommand("fcc-cost", "the FCC study at the default step against the fine step, extrapolated");
  fc->add_option("--dir", dir, "the benchmark's folder (study/, study.clock, rate.log)")->required();
  add_fine(fc);
  CLI::App *pc = app.add_subcommand("path-cost", "one random preparation path, stage by stage");
  pc->add_option("--logs", logs, "the stages' LIGGGHTS logs, in the order to list them")->required();
  pc->add_option("--spheres", spheres, "spheres of the path")->required()->check(CLI::Range(1.0, 1e9));
  pc->add_option("--prepare-txt", prepare_txt, "prepare-random.sh's output (its 'stage took' lines)");
  pc->add_option("--clock", clock, "this invocation's clock file");
  return tool::run(app, argc, argv, [&] {
    if (cc->parsed()) return contact_cost(log);
    if (sc->parsed()) return scaling(dir, repeats, state);
    if (fr->parsed()) {
      std::printf("%.9g\n", static_cast<double>(measure) * fine_dt);
      return 0;
    }
    if (fc->parsed()) return fcc_cost(dir, measure, fine_dt);
    return path_cost(logs, spheres, prepare_txt, clock);
  });
}
