// wave-velocity: the wave velocity of one run by three methods (paper Figs. 5-6; README "Picking
// rules"):
//   p-p    first transmitter stress peak to the first major receiver peak of the same sign
//   dl-dt  slope of the displacement maxima of the spheres on the line (10 % - 90 % of the sample)
//   xcorr  lag of the largest transmitter-receiver stress cross-correlation
// Writes PREFIX.velocity.csv, PREFIX.signals.csv/.png (Fig. 6), PREFIX.arrivals.csv,
// PREFIX.line.png (Fig. 5), PREFIX.spacetime.csv/.png (the wavefront along the line). A method that cannot give an answer says why and the tool exits with 3.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <string>
#include <vector>

#include "common/tool.h"
#include "common/plot.h"
#include "vtk/series_traces.h"
#include "wave/picking.h"
#include "wave/run_files.h"

namespace {

// A free-text cell: the CSV has no quoting, so a comma becomes a semicolon (one cell per column).
std::string csv_cell(std::string text) {
  for (char &c : text)
    if (c == ',' || c == '\n') c = ';';
  return text;
}

struct Options {
  std::string run, out, series, direction = "x", displacement = "c_disp[1-3]", id = "id";
  double f = 0, step_time = 0;
  bool no_plot = false;
};

void write_signals(const std::string &out, const wave::WallSignals &w, bool plots) {
  FILE *f = std::fopen((out + ".signals.csv").c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + out + ".signals.csv");
  std::fprintf(f, "t_ms,X_transmitter_nm,sigma_transmitter_Pa,sigma_receiver_Pa\n");
  for (std::size_t i = 0; i < w.input.t.size(); ++i)
    std::fprintf(f, "%.9g,%.9g,%.9g,%.9g\n", 1e3 * w.input.t[i], 1e9 * w.input.y[i],
                 w.transmitter.y[i], w.receiver.y[i]);
  std::fclose(f);
  if (plots)
    plot::png(out + ".signals.png",
              "set xlabel 't [ms]'\nset ylabel 'stress change at the wall [Pa]'\nset title 'Wall "
              "stresses (paper Fig. 6)'\n"
              "plot " +
                  plot::quoted(out + ".signals.csv") +
                  " using 1:3 with lines lw 2 title 'transmitter', '' using 1:4 with lines lw 2 "
                  "title 'receiver'");
}

void write_line(const std::string &out, const wave::LineTraces &L,
                const std::vector<wave::Arrival> &arrivals, const wave::Velocity &v,
                const wave::RunInfo &r, bool plots) {
  FILE *f = std::fopen((out + ".arrivals.csv").c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + out + ".arrivals.csv");
  // on_line 0: a maximum more than half a period off the line of the others, left out of the fit
  std::fprintf(f, "id,z_mm,t_arrival_ms,on_line\n");
  for (const auto &a : arrivals)
    std::fprintf(f, "%ld,%.9g,%.9g,%d\n", a.id, 1e3 * (a.z - r.z_bottom), 1e3 * a.t,
                 a.on_line ? 1 : 0);
  std::fclose(f);
  // traces offset by their height (Fig. 5): u scaled so that 2A spans 2 sphere diameters
  FILE *g = std::fopen((out + ".line_traces.csv").c_str(), "w");
  if (!g) throw std::runtime_error("cannot write " + out + ".line_traces.csv");
  std::vector<std::size_t> order(L.id.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return L.z[a] < L.z[b]; });
  // (records without D: the spacing of the two lowest spheres of the line, about a diameter; it only
  // scales the plot)
  const double D = r.D > 0              ? r.D
                   : order.size() >= 2 ? L.z[order[1]] - L.z[order[0]]
                                       : r.length() / 10;
  const double scale = 2 * 1e3 * D / (2 * r.A);  // mm of plot per m of displacement
  std::fprintf(g, "t_ms");
  for (std::size_t k : order) std::fprintf(g, ",z%ld", L.id[k]);
  std::fprintf(g, "\n");
  for (std::size_t i = 0; i < L.t.size(); ++i) {
    std::fprintf(g, "%.9g", 1e3 * L.t[i]);
    for (std::size_t k : order)
      std::fprintf(g, ",%.6g", 1e3 * (L.z[k] - r.z_bottom) + scale * L.u[k][i]);
    std::fprintf(g, "\n");
  }
  std::fclose(g);
  if (!plots) return;
  std::string fit;
  if (v.ok) {
    // drawn through a maximum of the fit (not one left out)
    const auto through = std::find_if(arrivals.begin(), arrivals.end(),
                                      [](const wave::Arrival &a) { return a.on_line; });
    char b[256];
    std::snprintf(
        b, sizeof b,
        ", (x - %.9g) * %.9g + %.9g with lines lw 2 dt 2 lc rgb 'red' title 'V_{dL/dt} = %.1f m/s'",
        1e3 * through->t, v.V, 1e3 * (through->z - r.z_bottom), v.V);
    fit = b;
  }
  // drawn from the space-time table (one block per sphere at most 600 moments, written before):
  // gnuplot reads it once, where the trace table is read once per sphere (a paper-scale line, 140
  // traces of 4,400 rows, took 6 s); u [nm] to mm of plot: the scale above
  char traces[96];
  std::snprintf(traces, sizeof traces, " using 1:($2 + %.9g * $3) with lines", 1e-9 * scale);
  plot::png(
      out + ".line.png",
      "set xlabel 't [ms]'\nset ylabel 'distance from the transmitter z [mm] (traces: "
      "displacement)'\n"
      "set title 'Displacements along the line (paper Fig. 5)'\nset key top left\nset yrange [-5:" +
          std::to_string(1e3 * r.length() + 10) +
          "]\n"
          "plot " + plot::quoted(out + ".spacetime.csv") + traces +
          " lc rgb '#606060' notitle, " +
          plot::arrival_maxima(out + ".arrivals.csv", 0.6, true,
                               std::count_if(arrivals.begin(), arrivals.end(),
                                             [](const wave::Arrival &a) { return !a.on_line; })) +
          fit,
      900, 800);
}

// Space-time picture (the wavefront without ParaView): the displacement of each sphere of the line
// against time and its height, on the diverging map of the 3-D views (range +- the pulse's largest
// |X|). At most 600 moments per sphere (the records are every step).
void write_spacetime(const std::string &out, const wave::LineTraces &L, const wave::RunInfo &r,
                     bool plots) {
  FILE *g = std::fopen((out + ".spacetime.csv").c_str(), "w");
  if (!g) throw std::runtime_error("cannot write " + out + ".spacetime.csv");
  std::vector<std::size_t> order(L.id.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return L.z[a] < L.z[b]; });
  const std::size_t every = std::max<std::size_t>(1, (L.t.size() + 599) / 600);
  std::fprintf(g, "# t_ms,z_mm,u_nm (one block per sphere of the line, by height)\n");
  for (std::size_t k : order) {
    for (std::size_t i = 0; i < L.t.size(); i += every)
      std::fprintf(g, "%.6g,%.6g,%.6g\n", 1e3 * L.t[i], 1e3 * (L.z[k] - r.z_bottom), 1e9 * L.u[k][i]);
    std::fprintf(g, "\n");
  }
  std::fclose(g);
  if (!plots || order.size() < 2) return;
  // line width: the median height step between the line's spheres, in pixels of the plot (about
  // 700 of 800 for the sample's length)
  std::vector<double> steps;
  for (std::size_t j = 1; j < order.size(); ++j) steps.push_back(L.z[order[j]] - L.z[order[j - 1]]);
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double width = std::clamp(steps[steps.size() / 2] / r.length() * 700 / 1.3, 1.0, 30.0);
  const double peak = 1e9 * wave::pulse_of(r).peak();
  char settings[512];
  std::snprintf(settings, sizeof settings,
                "set palette defined (-1 '#3b4cc0', 0 '#dddddd', 1 '#b40426')\nset cbrange [%g:%g]\n"
                "set yrange [0:%g]\n",
                -peak, peak, 1e3 * r.length());
  plot::png(out + ".spacetime.png",
            std::string(settings) +
                "set xlabel 't [ms]'\nset ylabel 'distance from the transmitter z [mm]'\n"
                "set cblabel 'displacement u_" + r.direction +
                " [nm]'\nset title 'Space-time: the wavefront along the line of spheres'\n"
                "plot " + plot::quoted(out + ".spacetime.csv") + " using 1:2:3 with lines lw " +
                std::to_string(width) + " palette notitle",
            900, 800);
}

int run(const Options &o) {
  const std::string prefix = o.run;
  const std::string out = o.out.empty() ? o.run : o.out;
  const bool plots = !o.no_plot;
  const wave::RunInfo r = wave::read_info(prefix);
  const wave::WallSignals w = wave::read_walls(r);
  const wave::LineTraces L = wave::read_line(r);
  std::vector<wave::Arrival> arrivals;
  const wave::Velocity pp = wave::peak_to_peak(r, w), xc = wave::cross_correlation(r, w);
  const wave::Velocity dl = wave::line_slope(r, L, arrivals, pp.ok ? pp.V : 0.0);
  write_signals(out, w, plots);
  write_spacetime(out, L, r, plots);
  write_line(out, L, arrivals, dl, r, plots);

  FILE *f = std::fopen((out + ".velocity.csv").c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + out + ".velocity.csv");
  std::fprintf(f, "method,V_m_per_s,time_s,distance_m,status,detail\n");
  const char *wave_name = r.shear() ? "V_S" : "V_P";
  std::vector<double> ok;
  bool all = true;
  for (const auto &m :
       {std::make_pair("p-p", pp), std::make_pair("dl-dt", dl), std::make_pair("xcorr", xc)}) {
    const wave::Velocity &v = m.second;
    if (v.ok) {
      ok.push_back(v.V);
      std::fprintf(f, "%s,%.9g,%.9g,%.9g,ok,%s\n", m.first, v.V, v.time, v.distance,
                   csv_cell(v.detail).c_str());
      std::printf("%s %-6s %10.4f m/s  (%s)\n", wave_name, m.first, v.V, v.detail.c_str());
    } else {
      all = false;
      std::fprintf(f, "%s,,,%.9g,no answer,%s\n", m.first, v.distance, csv_cell(v.why).c_str());
      std::printf("%s %-6s no answer: %s\n", wave_name, m.first, v.why.c_str());
    }
  }
  if (ok.size() >= 2) {
    const double lo = *std::min_element(ok.begin(), ok.end()),
                 hi = *std::max_element(ok.begin(), ok.end());
    double mean = 0;
    for (double x : ok) mean += x / ok.size();
    std::fprintf(f, "spread,%.9g,,,ok,(max - min) / mean of the methods with an answer\n",
                 (hi - lo) / mean);
    std::printf("spread between methods: %.2f %%\n", 100 * (hi - lo) / mean);
  }
  std::fclose(f);
  return all ? 0 : 3;
}

// --series: V,dL/dt from the snapshots of any run (docs/series_velocity.md): every sphere between 10 %
// and 90 % of the sample's height is picked like the spheres of the line, its arrival refined between
// snapshots, and the slope fitted. The snapshot interval bounds the result: no pick is off by more than
// half an interval, so V is within interval / T_span of the fit to exact arrivals (T_span: the picked
// spheres' spread of arrival times); the expected error, with errors spread evenly, is far smaller.
int run_series(const Options &o) {
  const bool pvd = o.series.size() > 4 && o.series.compare(o.series.size() - 4, 4, ".pvd") == 0;
  const std::string base = pvd ? o.series.substr(0, o.series.size() - 4) : "";
  wave::RunInfo r;
  if (pvd && o.f == 0 && std::filesystem::exists(base + ".wave.txt")) {
    r = wave::read_info(base);  // a run of this project: its pulse and walls
  } else {
    if (!(o.f > 0)) throw tool::UsageError("--series of another run needs --f, the pulse's frequency [Hz]");
    if (o.direction != "x" && o.direction != "y" && o.direction != "z")
      throw tool::UsageError("--direction must be x, y or z");
    r.direction = o.direction;
    r.f = o.f;
    r.T_pulse = 1 / o.f;
  }
  const auto entries = pvd ? snapshots::read_pvd(o.series)
                           : series_traces::read_pattern(o.series, o.step_time);
  const std::string displacement = o.displacement == "positions" ? "" : o.displacement;
  series_traces::Traces T =
      series_traces::read(entries, o.id, displacement, r.component());
  if (!pvd || r.z_top == 0) {  // the walls from the spheres: a radius beyond the outermost centres
    r.z_bottom = T.z_min - T.radius;
    r.z_top = T.z_max + T.radius;
  }
  // a sphere that moves by more than its radius is not in a small-strain wave (from positions: it
  // crossed a periodic boundary); it is left out and counted
  const double limit = T.radius > 0 ? T.radius : 1e-3 * (T.z_max - T.z_min);
  wave::LineTraces L;
  L.t = T.line.t;
  std::size_t left_out = 0;
  for (std::size_t k = 0; k < T.line.id.size(); ++k) {
    double largest = 0;
    for (double u : T.line.u[k]) largest = std::fmax(largest, std::fabs(u));
    if (largest > limit) { ++left_out; continue; }
    L.id.push_back(T.line.id[k]);
    L.z.push_back(T.line.z[k]);
    L.u.push_back(T.line.u[k]);
  }
  std::vector<wave::Arrival> arrivals;
  const wave::Velocity v = wave::line_slope(r, L, arrivals, 0.0, 0);
  double t_lo = HUGE_VAL, t_hi = -HUGE_VAL;
  for (const auto &a : arrivals) { t_lo = std::fmin(t_lo, a.t); t_hi = std::fmax(t_hi, a.t); }
  const double bound = arrivals.size() >= 2 && t_hi > t_lo ? T.interval / (t_hi - t_lo) : HUGE_VAL;
  const std::string out = !o.out.empty() ? o.out : pvd ? base : "series";
  FILE *f = std::fopen((out + ".series_velocity.csv").c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + out + ".series_velocity.csv");
  std::fprintf(f, "method,V_m_per_s,spheres,snapshots,interval_s,relative_bound,status,detail\n");
  const char *name = r.shear() ? "V_S" : "V_P";
  if (v.ok) {
    std::fprintf(f, "dl-dt-series,%.9g,%d,%zu,%.9g,%.6g,ok,%s\n", v.V, v.points, L.t.size(),
                 T.interval, bound, csv_cell(v.detail).c_str());
    std::printf("%s dl-dt (series) %10.4f m/s  (%d spheres of %zu, %zu snapshots every %.4g s: "
                "within %.3g %% of exact arrivals; %zu spheres left out)\n",
                name, v.V, v.points, T.line.id.size(), L.t.size(), T.interval, 100 * bound, left_out);
  } else {
    std::fprintf(f, "dl-dt-series,,%d,%zu,%.9g,,no answer,%s\n", v.points, L.t.size(), T.interval,
                 csv_cell(v.why).c_str());
    std::printf("%s dl-dt (series) no answer: %s\n", name, v.why.c_str());
  }
  std::fclose(f);
  return v.ok ? 0 : 3;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "wave-velocity: V by P-P, dL/dt and cross-correlation of a wave run (PREFIX.wave.txt, "
      ".walls.txt,\n"
      ".line.dump from decks/wave.liggghts or lattice-chain) and their spread; exit 3 if a method "
      "has no answer"};
  app.name("wave-velocity");
  Options o;
  auto *run_option = app.add_option("--run", o.run, "prefix of the wave run");
  auto *series_option = app.add_option(
      "--series", o.series,
      "V,dL/dt from a VTK series instead: a .pvd, or NAME_*.vtu of any LIGGGHTS run (dump custom/vtk)");
  run_option->excludes(series_option);
  app.add_option("--out", o.out, "output prefix (default: the run's, the .pvd's or 'series')");
  app.add_option("--f", o.f, "--series of another run: the pulse's frequency [Hz]");
  app.add_option("--direction", o.direction, "--series of another run: x or y (S-wave) or z (P-wave)");
  app.add_option("--step-time", o.step_time, "--series NAME_*.vtu: the run's time step [s]");
  app.add_option("--displacement", o.displacement,
                 "--series: the displacement array (3 components), or 'positions'");
  app.add_option("--id", o.id, "--series: the sphere id array");
  app.add_flag("--no-plot", o.no_plot, "no PNG figures");
  return tool::run(app, argc, argv, [&] {
    if (o.series.empty() && o.run.empty()) throw tool::UsageError("--run or --series is required");
    return o.series.empty() ? run(o) : run_series(o);
  });
}
