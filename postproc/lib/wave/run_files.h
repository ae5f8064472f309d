// Reads one wave run (decks/wave.liggghts or lattice-chain): PREFIX.wave.txt (what was run),
// PREFIX.walls.txt (forces on both walls) and PREFIX.line.dump (displacements along the line), and
// turns wall forces into the stress changes the paper plots (Figs. 6-7).
//   Sign convention: both wall signals are the stress component sigma_z<d> of the sample at that
//   wall, tension positive (d = x or y for S-waves, z for P-waves): sigma_T = dF_bottom / A, sigma_R =
//   -dF_top / A with F the force on the wall from the spheres and d the change from the first
//   record. A pulse that starts with positive X gives a negative first peak at both walls.
#ifndef LIGGGHTS_ROUGH_WAVE_RUN_FILES_H
#define LIGGGHTS_ROUGH_WAVE_RUN_FILES_H

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/dump_reader.h"
#include "common/keyvalue.h"
#include "common/table_reader.h"
#include "wave/pulse.h"
#include "wave/series.h"

namespace wave {

struct RunInfo {
  std::string prefix, direction, pulse;
  double area = 0, z_bottom = 0, z_top = 0, f = 0, A = 0, T_pulse = 0, dt = 0, t_end = 0, t_run = 0,
         S_q = 0;  // t_run: the true end
  double D = 0;    // sphere diameter [m] (0: a record written before it was recorded)
  long step0 = 0;
  // what the deck ran: its steps and the output intervals in steps (0: not recorded, older runs)
  long steps_run = 0, record_every = 0, line_every = 0;
  // the step of the last output of an interval: LIGGGHTS writes on multiples of it (absolute steps)
  double last_output_time(long every) const {
    const long last = (step0 + steps_run) / every * every;
    return (last - step0) * dt;
  }
  double length() const { return z_top - z_bottom; }  // transmitter-to-receiver wall distance
  bool shear() const { return direction != "z"; }
  // the component of forces and displacements along the transmitter's motion: 0, 1, 2 for x, y, z
  int component() const { return direction == "x" ? 0 : direction == "y" ? 1 : 2; }
};

// The transmitter's pulse of a run (a Hann pulse's periods from its duration).
inline Pulse pulse_of(const RunInfo &r) {
  Pulse p;
  p.shape = r.pulse;
  p.f = r.f;
  p.A = r.A;
  if (p.shape == "hann") p.cycles = static_cast<int>(std::lround(r.T_pulse * r.f));
  p.check();
  return p;
}

inline RunInfo read_info(const std::string &prefix) {
  const keyvalue::File f(prefix + ".wave.txt");
  RunInfo r;
  r.prefix = prefix;
  r.direction = f.text("direction");
  if (r.direction != "x" && r.direction != "y" && r.direction != "z")
    throw std::runtime_error(prefix + ".wave.txt: direction must be x, y or z, got '" + r.direction +
                             "'");
  r.pulse = f.text("pulse");
  r.area = f.number("area");
  r.z_bottom = f.number("z_bottom");
  r.z_top = f.number("z_top");
  r.f = f.number("f");
  r.A = f.number("A");
  r.T_pulse = f.number("T_pulse");
  r.dt = f.number("dt");
  r.t_end = f.number("t_end");
  r.t_run = f.has("t_run") ? f.number("t_run") : r.t_end;
  r.S_q = f.number("S_q");
  if (f.has("D")) r.D = f.number("D");
  const double step0 = f.number("step0");
  if (!(step0 >= 0 && step0 < 1e15)) throw std::runtime_error(prefix + ".wave.txt: step0 must be a step number in [0, 1e15)");
  r.step0 = static_cast<long>(step0);
  for (auto [key, into] : {std::pair<const char *, long *>{"steps_run", &r.steps_run}, {"record_every", &r.record_every}, {"line_every", &r.line_every}}) {
    if (!f.has(key)) continue;
    const double v = f.number(key);
    if (!(v >= 1 && v < 1e13 && v == std::floor(v))) throw std::runtime_error(prefix + ".wave.txt: " + key + " must be a whole number of steps >= 1");
    *into = static_cast<long>(v);
  }
  // plausible values only (SI): a corrupt number must not pass as another wave
  const bool ok = r.area > 0 && r.area < 1e6 && std::fabs(r.z_bottom) < 1e3 && std::fabs(r.z_top) < 1e3 && r.z_top > r.z_bottom &&
                  r.f > 0 && r.f <= 1e9 && std::fabs(r.A) < 1 && r.T_pulse > 0 && r.T_pulse < 10 && r.dt > 0 && r.dt < 1 &&
                  r.t_end > 0 && r.t_end <= 10 && r.t_run > 0 && r.t_run <= 20 && r.step0 >= 0 && r.S_q >= 0 && r.S_q <= 1 && r.D >= 0 && r.D < 1e3;
  if (!ok)
    throw std::runtime_error(prefix + ".wave.txt: needs area in (0, 1e6) m^2, walls within 1e3 m with z_top > z_bottom, f in (0, 1e9] Hz, "
                             "|A| < 1 m, T_pulse in (0, 10) s, dt in (0, 1) s, t_end in (0, 10] s, step0 >= 0 and S_q in [0, 1] m");
  return r;
}

struct WallSignals {
  Series input;        // X(t) of the transmitter [m]
  Series transmitter;  // sigma_T [Pa]
  Series receiver;     // sigma_R [Pa]
  double record_dt = 0;
};

// The rows of PREFIX.walls.txt (t, X, F_bottom xyz, F_top xyz), checked: times rise evenly (a
// deleted or repeated row shows as a gap) and reach the run's declared end (PREFIX.wave.txt: t_run,
// or t_end of older records), so a record that stops short is a cut run (killed, disk full), not a
// shorter wave.
inline std::vector<std::vector<double>> read_wall_rows(const RunInfo &r) {
  const std::string path = r.prefix + ".walls.txt";
  const auto rows = table::read(path, 8, 16);
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (!(rows[i][0] > rows[i - 1][0]))
      throw table::FormatError(path + ": times do not increase at data row " +
                               std::to_string(i + 1));
  const double record_dt = (rows.back()[0] - rows.front()[0]) / (rows.size() - 1);
  const double expected_end = r.steps_run > 0 && r.record_every > 0 ? r.last_output_time(r.record_every) : r.t_run;
  const double allowed = r.steps_run > 0 && r.record_every > 0 ? 0.5 * record_dt : 1.5 * record_dt;
  if (rows.back()[0] < expected_end - allowed)
    throw table::FormatError(path + ": the record ends at t = " + std::to_string(rows.back()[0]) + " s, before the run's end " +
                             std::to_string(expected_end) + " s (" + r.prefix + ".wave.txt): a cut run (killed?); run it again");
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (std::fabs(rows[i][0] - rows[i - 1][0] - record_dt) > 1e-3 * record_dt + 1e-15)
      throw table::FormatError(path + ": records are not evenly spaced in time (row " +
                               std::to_string(i + 1) + ")");
  return rows;
}

inline WallSignals read_walls(const RunInfo &r) {
  const auto rows = read_wall_rows(r);
  const int c = r.component();  // force component along the motion
  WallSignals w;
  const double fb0 = rows[0][2 + c], ft0 = rows[0][5 + c];
  for (const auto &row : rows) {
    w.input.t.push_back(row[0]);
    w.input.y.push_back(row[1]);
    w.transmitter.t.push_back(row[0]);
    w.transmitter.y.push_back((row[2 + c] - fb0) / r.area);
    w.receiver.t.push_back(row[0]);
    w.receiver.y.push_back(-(row[5 + c] - ft0) / r.area);
  }
  w.record_dt = (rows.back()[0] - rows.front()[0]) / (rows.size() - 1);
  return w;
}

// Displacement along the motion of each sphere on the line: z (first frame) and the trace u(t).
struct LineTraces {
  std::vector<double> t;
  std::vector<long> id;
  std::vector<double> z;
  std::vector<std::vector<double>> u;  // u[particle][frame]
};

inline LineTraces read_line(const RunInfo &r) {
  const std::string path = r.prefix + ".line.dump";
  const auto frames = dump::read(path);
  if (frames.size() < 8)
    throw dump::FormatError(path + ": " + std::to_string(frames.size()) +
                            " frames, at least 8 needed");
  LineTraces L;
  const auto &f0 = frames.front();
  const int cid = f0.column("id"), cz = f0.column("z");
  std::map<long, std::size_t> index;
  for (const auto &a : f0.atoms) {
    index[static_cast<long>(a[cid])] = L.id.size();
    L.id.push_back(static_cast<long>(a[cid]));
    L.z.push_back(a[cz]);
  }
  if (L.id.empty())
    throw dump::FormatError(path + ": the line holds no spheres (line position or radius?)");
  const double line_dt = (frames.back().step - f0.step) * r.dt / (frames.size() - 1);
  const double line_end = r.steps_run > 0 && r.line_every > 0 ? r.last_output_time(r.line_every) : r.t_run;
  if ((frames.back().step - r.step0) * r.dt < line_end - (r.steps_run > 0 && r.line_every > 0 ? 0.5 : 1.5) * line_dt)
    throw dump::FormatError(path + ": the last frame is at t = " + std::to_string((frames.back().step - r.step0) * r.dt) +
                            " s, before the run's end " + std::to_string(line_end) + " s: a cut run (killed?); run it again");
  L.u.assign(L.id.size(), std::vector<double>(frames.size(), 0.0));
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const auto &f = frames[k];
    if (f.atoms.size() != L.id.size())
      throw dump::FormatError(path + ": frame at step " + std::to_string(f.step) + " has " +
                              std::to_string(f.atoms.size()) + " spheres, the first " +
                              std::to_string(L.id.size()));
    L.t.push_back((f.step - r.step0) * r.dt);
    const int fid = f.column("id"), fu = f.column("c_disp[" + std::to_string(r.component() + 1) + "]");
    for (const auto &a : f.atoms) {
      auto it = index.find(static_cast<long>(a[fid]));
      if (it == index.end())
        throw dump::FormatError(path + ": sphere " + std::to_string(a[cid]) +
                                " is not in the first frame");
      L.u[it->second][k] = a[fu];
    }
  }
  return L;
}

}  // namespace wave

#endif
