// bench-figures: the figures the benchmarks in bench/ print, computed from what their runs left (the
// scripts run LIGGGHTS and the tools; this reads the logs, clocks and records and does the
// arithmetic). Every timing quoted from repeats is a median (the machine is shared and noisy), every
// comparison a ratio to the stock model or to one rank. Subcommands:
//   contact-cost  per-step cost of each contact model of bench/contact_cost.sh's single LIGGGHTS run
//   scaling       1 against 2 MPI ranks on one wave (bench/mpi_scaling.sh)
//   fine-run      the end time of a run of N steps of the paper's step (bench/fcc_study_cost.sh)
//   fcc-cost      the paper-scale FCC study at the default step against the paper's 1e-9 s
//   path-cost     one random preparation path, stage by stage (bench/preparation_cost.sh)
//   sweep-row     one time step of bench/timestep_sweep.sh: its row of OUT/sweep.raw
//   sweep-table   OUT/sweep.raw with each row's differences from the finest step's (the first row)
//   length-table  bench/sample_length.sh's V_S per lattice length against the paper's 200 layers
//   random-sample the spheres and aspect ratio of a random sample L x W (bench/sample_size_random.sh)
//   size-summary  its realisations per size: mean V_S, standard error, difference from the first size
// A clock file is the `key value` text the scripts write around a run: `start S` and `end S`, in
// seconds since the epoch (date +%s.%N).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/csv_reader.h"
#include "common/dump_reader.h"
#include "common/keyvalue.h"
#include "common/liggghts_log.h"
#include "common/sample_stats.h"
#include "common/strict.h"
#include "common/tool.h"
#include "packing/random_sample.h"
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

// fcc-cost: OUT/study (the default-step study, its wall time in OUT/study.clock), OUT/rate.log (a short
// run of the smooth 0.1 MPa wave at the fine step): the steps every wave would need at the fine
// step (OUT/extrapolation.csv), their loop time at the measured rate, and the ratios.
int fcc_cost(const std::string &out, double fine_dt) {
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
  // the rate from the rate run's own loops (the deck runs whole stability-check chunks, so its steps
  // may exceed the MEASURE asked for)
  double rate_loop = 0, rate_steps = 0;
  for (const auto &l : liggghts_log::loops_of(out + "/rate.log")) rate_loop += l.seconds, rate_steps += l.steps;
  if (!(rate_loop > 0 && rate_steps > 0))
    throw std::runtime_error(out + "/rate.log: no loop time (the rate run did not run?)");
  const double rate = rate_steps / rate_loop, fine_s = fine_steps / rate;
  std::printf("paper-scale FCC study, %zu waves: default step %.1f s wall (LIGGGHTS loops %.1f s, "
              "preparation and postprocessing included)\n",
              prefixes.size(), default_s, loop_default);
  std::printf("at %g s: %.1f steps/s measured over %.0f steps -> %.0f s of LIGGGHTS loops extrapolated\n",
              fine_dt, rate, rate_steps, fine_s);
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

// sweep-row: the figures of one wave run of the time-step sweep, from its files: PREFIX.clock (wall),
// PREFIX.log (loop time; particle-steps = steps x atoms over every run, the re-seating included; the
// largest kinetic energy from the thermo column named KinEng), PREFIX.velocity.csv (V_S where the
// run answered), and the text the scripts kept of wave-signal-difference and wave-energy (read by
// their wording: "receiver stress: RMS difference X %, largest Y %", "balance (...): largest Z %").
double percent_in(const std::string &path, const std::string &line_start, const std::string &key) {
  std::ifstream in(path);
  if (!in) return NAN;  // the step had none (unstable, or no energy run)
  long number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.rfind(line_start, 0) == 0)
      return liggghts_log::number_after(line, key, path + ":" + std::to_string(number));
  }
  return NAN;
}

// a failed run has no velocity record: its cells stay empty
std::string velocity_cell(const std::string &prefix, const std::string &method) {
  if (!fs::exists(prefix + ".velocity.csv")) return "";
  return wave::velocity_text_of(csv::Table(prefix + ".velocity.csv"), method);
}

int sweep_row(const std::string &run, const std::string &dt_text, const std::string &critical, const std::string &status,
              const std::string &signal, const std::string &energy) {
  double dt = 0;
  if (!strict::parse_double(dt_text, dt) || !(dt > 0))
    throw tool::UsageError("--dt: '" + strict::printable(dt_text) + "' is not a positive time step");
  const double dt_critical = csv::Table(critical).number(0, "dt_critical");
  const double wall = wall_seconds(run + ".clock");
  std::ifstream in(run + ".log");
  if (!in) throw std::runtime_error(run + ".log: cannot read the wave's LIGGGHTS log");
  double particle_steps = 0, loop = 0, ke_max = 0;
  int ke_column = -1;
  std::size_t thermo_words = 0;
  long number = 0, step = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string t; words >> t;) w.push_back(t);
    if (liggghts_log::is_loop_line(line)) {
      const auto l = liggghts_log::parse_loop(line, run + ".log:" + std::to_string(number));
      particle_steps += l.steps * l.atoms, loop += l.seconds;
      ke_column = -1;  // a thermo block ends with its run
    } else if (!w.empty() && w[0] == "Step") {
      const auto it = std::find(w.begin(), w.end(), "KinEng");
      ke_column = it == w.end() ? -1 : static_cast<int>(it - w.begin());
      thermo_words = w.size();
    } else if (ke_column >= 0 && w.size() == thermo_words && strict::parse_long(w[0], step)) {  // a thermo row
      double v = 0;
      if (strict::parse_double(w[ke_column], v)) ke_max = std::max(ke_max, v);
    }
  }
  std::printf("%s,%s,%.2f,%s,%s,%s,%.6g,%s,%.2f,%s,%s,%s\n", dt_text.c_str(), wave::cell(dt / dt_critical, "%.4g").c_str(),
              wall, wave::cell(particle_steps, "%.4g").c_str(), velocity_cell(run, "p-p").c_str(),
              velocity_cell(run, "dl-dt").c_str(), ke_max, status.c_str(), loop,
              wave::cell(percent_in(signal, "receiver stress:", "RMS difference "), "%.4g").c_str(),
              wave::cell(percent_in(signal, "receiver stress:", "largest "), "%.4g").c_str(),
              wave::cell(percent_in(energy, "balance (", "largest "), "%.6g").c_str());
  return 0;
}

// sweep-table: the raw table with err_pp_percent and err_dl_percent (V_S against the first row's, in
// per cent) and energy_drift_vs_finest_percent (the energy balance beyond the first row's: in a
// random packing the finest step's balance holds the friction of the few contacts that slide,
// docs/energy_balance.md), empty where either has no value.
int sweep_table(const std::string &raw, const std::string &out) {
  const csv::Table t(raw);
  std::ofstream o(out);
  const auto joined = [](const std::vector<std::string> &cells) {
    std::string line;
    for (std::size_t c = 0; c < cells.size(); ++c) line += (c ? "," : "") + cells[c];
    return line;
  };
  o << joined(t.header()) << ",err_pp_percent,err_dl_percent,energy_drift_vs_finest_percent\n";
  const double pp0 = t.number_or_nan(0, "V_pp"), dl0 = t.number_or_nan(0, "V_dl"),
               eb0 = t.number_or_nan(0, "energy_balance_percent");
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const double pp = t.number_or_nan(r, "V_pp"), dl = t.number_or_nan(r, "V_dl"),
                 eb = t.number_or_nan(r, "energy_balance_percent");
    o << joined(t.cells(r)) << "," << wave::cell(100 * (pp / pp0 - 1)) << "," << wave::cell(100 * (dl / dl0 - 1))
      << "," << wave::cell(eb - eb0, "%.4g") << "\n";
  }
  if (!o) throw std::runtime_error("cannot write " + out);
  return 0;
}

// length-table: rows S_q,sigma,layers,V_pp,V_dl (the lattice chain's V_S); for every (S_q, sigma)
// each length against that pair's row at the reference length, in per cent (empty without answer).
int length_table(const std::string &raw, const std::string &out, double reference_layers) {
  const csv::Table t(raw);
  std::ofstream o(out);
  o << "S_q,sigma,layers,V_pp,V_dl,err_pp_percent,err_dl_percent\n";
  const auto reference_row = [&](std::size_t r) {
    for (std::size_t i = 0; i < t.rows(); ++i)
      if (t.text(i, "S_q") == t.text(r, "S_q") && t.text(i, "sigma") == t.text(r, "sigma") &&
          t.number(i, "layers") == reference_layers)
        return i;
    throw std::runtime_error(raw + ": no row of " + wave::cell(reference_layers) + " layers for S_q " +
                             t.text(r, "S_q") + ", sigma " + t.text(r, "sigma"));
  };
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (t.number(r, "layers") == reference_layers) continue;
    const std::size_t ref = reference_row(r);
    o << t.text(r, "S_q") << "," << t.text(r, "sigma") << "," << t.text(r, "layers") << "," << t.text(r, "V_pp")
      << "," << t.text(r, "V_dl") << ","
      << wave::cell(100 * (t.number_or_nan(r, "V_pp") / t.number_or_nan(ref, "V_pp") - 1), "%.3f") << ","
      << wave::cell(100 * (t.number_or_nan(r, "V_dl") / t.number_or_nan(ref, "V_dl") - 1), "%.3f") << "\n";
  }
  if (!o) throw std::runtime_error("cannot write " + out);
  return 0;
}

// size-summary: OUT/runs.csv (a row per realisation: L_over_D, W_over_D, n, V_pp, V_dl) -> per size,
// in the order first met: the mean of each V_S, its standard error sd / sqrt(k) (0 for one
// realisation), and the difference from the first size in per cent, standard errors in quadrature.
int size_summary(const std::string &runs, const std::string &out) {
  const csv::Table t(runs);
  struct Size {
    std::string L, W, n;
    int realisations = 0;
    std::map<std::string, std::vector<double>> v;
  };
  std::vector<Size> sizes;
  const std::vector<std::string> methods{"V_pp", "V_dl"};
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::string L = t.text(r, "L_over_D"), W = t.text(r, "W_over_D");
    auto it = std::find_if(sizes.begin(), sizes.end(), [&](const Size &z) { return z.L == L && z.W == W; });
    if (it == sizes.end()) it = sizes.insert(sizes.end(), Size{L, W, t.text(r, "n"), 0, {}});
    ++it->realisations;
    for (const auto &m : methods) {
      const double v = t.number_or_nan(r, m);
      if (std::isfinite(v)) it->v[m].push_back(v);
    }
  }
  // each size's mean and standard error per method, once (absent without an answer)
  struct Stat {
    double mean = 0, se = 0;
  };
  std::vector<std::map<std::string, Stat>> stats(sizes.size());
  for (std::size_t i = 0; i < sizes.size(); ++i)
    for (const auto &[m, v] : sizes[i].v) {
      Stat st;
      for (double x : v) st.mean += x;
      st.mean /= v.size();
      double ss = 0;
      for (double x : v) ss += (x - st.mean) * (x - st.mean);
      st.se = v.size() > 1 ? std::sqrt(ss / (v.size() - 1)) / std::sqrt(static_cast<double>(v.size())) : 0;
      stats[i][m] = st;
    }
  std::ofstream o(out);
  o << "L_over_D,W_over_D,n,realizations,V_pp,se_pp,V_dl,se_dl,diff_pp_percent,se_diff_pp,diff_dl_percent,"
       "se_diff_dl\n";
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const Size &z = sizes[i];
    o << z.L << "," << z.W << "," << z.n << "," << z.realisations;
    for (const auto &m : methods) {
      const auto it = stats[i].find(m);
      if (it != stats[i].end())
        o << "," << wave::cell(it->second.mean, "%.2f") << "," << wave::cell(it->second.se, "%.2f");
      else
        o << ",,";
    }
    for (const auto &m : methods) {
      const auto it = stats[i].find(m), it0 = stats[0].find(m);
      if (it == stats[i].end() || it0 == stats[0].end())
        o << ",,";
      else if (i == 0)
        o << ",0,";  // the reference itself
      else {
        const Stat &x = it->second, &ref = it0->second;
        o << "," << wave::cell(100 * (x.mean / ref.mean - 1), "%.2f") << ","
          << wave::cell(100 * std::hypot(x.se / ref.mean, x.mean * ref.se / (ref.mean * ref.mean)), "%.2f");
      }
    }
    o << "\n";
  }
  if (!o) throw std::runtime_error("cannot write " + out);
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{"bench-figures: the figures of the benchmarks in bench/ (medians, ratios, rates) from "
               "the logs, clocks and records their runs left"};
  app.name("bench-figures");
  app.require_subcommand(1);
  std::string log, dir, state, prepare_txt, clock, out_csv;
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
  CLI::App *fr = app.add_subcommand("fine-run", "the end time [s] of MEASURE steps of FINE_DT (the rate run's t_end)");
  fr->add_option("--measure", measure, "steps of the rate run")->check(CLI::Range(1L, 1000000000L));
  fr->add_option("--fine-dt", fine_dt, "the fine time step [s] (the paper's: 1e-9 s)")->check(CLI::Range(1e-15, 1e-3));
  CLI::App *fc = app.add_subcommand("fcc-cost", "the FCC study at the default step against the fine step, extrapolated");
  fc->add_option("--dir", dir, "the benchmark's folder (study/, study.clock, rate.log)")->required();
  fc->add_option("--fine-dt", fine_dt, "the fine time step [s] (the paper's: 1e-9 s)")->check(CLI::Range(1e-15, 1e-3));
  CLI::App *pc = app.add_subcommand("path-cost", "one random preparation path, stage by stage");
  pc->add_option("--logs", logs, "the stages' LIGGGHTS logs, in the order to list them")->required();
  pc->add_option("--spheres", spheres, "spheres of the path")->required()->check(CLI::Range(1.0, 1e9));
  pc->add_option("--prepare-txt", prepare_txt, "prepare-random.sh's output (its 'stage took' lines)");
  pc->add_option("--clock", clock, "this invocation's clock file");
  std::string run, critical, status = "ok", signal, energy, raw;
  std::string dt;
  CLI::App *sr = app.add_subcommand("sweep-row", "one time step's row of the time-step sweep");
  sr->add_option("--run", run, "prefix of the wave run (.clock, .log, .velocity.csv)")->required();
  sr->add_option("--dt", dt, "its time step [s], as the sweep names it")->required();
  sr->add_option("--critical", critical, "critical-timestep's CSV of the state")->required();
  sr->add_option("--status", status, "ok, unstable or failed")->check(CLI::IsMember({"ok", "unstable", "failed"}));
  sr->add_option("--signal", signal, "wave-signal-difference's output against the finest step");
  sr->add_option("--energy", energy, "wave-energy's output of the energy run");
  CLI::App *st = app.add_subcommand("sweep-table", "the sweep with its differences from the finest step");
  st->add_option("--raw", raw, "OUT/sweep.raw")->required();
  st->add_option("--out", out_csv, "the table to write (OUT/sweep.csv)")->required();
  double reference_layers = 200, length = 0, width = 0;
  std::string print = "n";
  CLI::App *lt = app.add_subcommand("length-table", "the lattice chain's V_S per length against the reference length");
  lt->add_option("--raw", raw, "rows S_q,sigma,layers,V_pp,V_dl")->required();
  lt->add_option("--out", out_csv, "the table to write")->required();
  lt->add_option("--reference-layers", reference_layers, "the reference length (the paper's 200 layers)");
  CLI::App *rs = app.add_subcommand("random-sample", "spheres (n) or aspect ratio of a random sample L x W x W (in D)");
  rs->add_option("--length", length, "L / D")->required()->check(CLI::Range(1.0, 1e5));
  rs->add_option("--width", width, "W / D (periodic)")->required()->check(CLI::Range(1.0, 1e5));
  rs->add_option("--print", print, "n or aspect")->check(CLI::IsMember({"n", "aspect"}));
  CLI::App *ss = app.add_subcommand("size-summary", "per sample size: mean V_S, standard error, difference from the first size");
  ss->add_option("--runs", raw, "OUT/runs.csv (a row per realisation)")->required();
  ss->add_option("--out", out_csv, "OUT/sizes.csv")->required();
  return tool::run(app, argc, argv, [&] {
    if (lt->parsed()) return length_table(raw, out_csv, reference_layers);
    if (rs->parsed()) {
      if (print == "n")
        std::printf("%ld\n", packing::spheres_of(length, width));
      else
        std::printf("%.6g\n", length / width);
      return 0;
    }
    if (ss->parsed()) return size_summary(raw, out_csv);
    if (sr->parsed()) return sweep_row(run, dt, critical, status, signal, energy);
    if (st->parsed()) return sweep_table(raw, out_csv);
    if (cc->parsed()) return contact_cost(log);
    if (sc->parsed()) return scaling(dir, repeats, state);
    if (fr->parsed()) {
      std::printf("%.9g\n", static_cast<double>(measure) * fine_dt);
      return 0;
    }
    if (fc->parsed()) return fcc_cost(dir, fine_dt);
    return path_cost(logs, spheres, prepare_txt, clock);
  });
}
