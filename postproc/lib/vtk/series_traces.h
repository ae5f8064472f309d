// The displacement traces of every sphere of a VTK series (LIGGGHTS' dump custom/vtk of any run, not
// only this project's), for V,dL/dt from snapshots (wave-velocity --series): a .pvd collection (times
// from its timestep attributes) or a file pattern NAME_*.vtu whose '*' is LIGGGHTS' step number (times
// = step x --step-time). Each sphere is followed by its id; its displacement along the pulse is the
// named vector array's component, or, when the series has only positions, its position minus its
// position in the first snapshot. Snapshots must be evenly spaced in time (the peak refinement assumes
// it) and hold the same spheres.
#ifndef LIGGGHTS_ROUGH_VTK_SERIES_TRACES_H
#define LIGGGHTS_ROUGH_VTK_SERIES_TRACES_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "vtk/snapshots.h"
#include "wave/run_files.h"

namespace series_traces {

// The snapshots of a pattern DIR/NAME_*.vtu, by step number (the '*').
inline std::vector<snapshots::Entry> read_pattern(const std::string &pattern, double step_time) {
  namespace fs = std::filesystem;
  const std::size_t star = pattern.find('*');
  if (star == std::string::npos || pattern.find('*', star + 1) != std::string::npos)
    throw std::runtime_error("--series " + pattern +
                             ": a .pvd, or a pattern with one '*' for the step (e.g. post/run_*.vtu)");
  if (!(step_time > 0))
    throw std::runtime_error("--series " + pattern +
                             ": a file pattern needs --step-time (LIGGGHTS' time step) [s]");
  const fs::path p(pattern);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : ".";
  const std::string name = p.filename().string();
  const std::size_t s = name.find('*');
  const std::string head = name.substr(0, s), tail = name.substr(s + 1);
  if (!fs::is_directory(dir)) throw std::runtime_error("--series " + pattern + ": no folder " + dir.string());
  std::vector<snapshots::Entry> out;
  for (const auto &e : fs::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    if (f.size() <= head.size() + tail.size() || f.rfind(head, 0) != 0 ||
        f.compare(f.size() - tail.size(), tail.size(), tail) != 0)
      continue;
    const std::string step = f.substr(head.size(), f.size() - head.size() - tail.size());
    if (step.find_first_not_of("0123456789") != std::string::npos) continue;
    out.push_back({std::stod(step) * step_time, e.path().string()});
  }
  if (out.empty()) throw std::runtime_error("--series " + pattern + ": no file matches");
  std::sort(out.begin(), out.end(),
            [](const snapshots::Entry &a, const snapshots::Entry &b) { return a.t < b.t; });
  return out;
}

struct Traces {
  wave::LineTraces line;  // every sphere, its z in the first snapshot, u along the pulse
  double z_min = 0, z_max = 0, radius = 0;  // of the sphere centres; the largest radius (0: none)
  double interval = 0;                       // between snapshots [s]
  double position_resolution = 0;  // of the stored positions [m] (their largest magnitude x epsilon)
};

// component: 0 (x, S-wave) or 2 (z, P-wave); displacement: a 3-component array, or empty for
// positions.
inline Traces read(const std::vector<snapshots::Entry> &series, const std::string &id_name,
                   const std::string &displacement, int component) {
  if (series.size() < 8)
    throw std::runtime_error(series.front().path + ": " + std::to_string(series.size()) +
                             " snapshots, at least 8 needed");
  Traces T;
  std::vector<double> gaps;
  for (std::size_t k = 1; k < series.size(); ++k) gaps.push_back(series[k].t - series[k - 1].t);
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  T.interval = gaps[gaps.size() / 2];  // the median: a missing snapshot shows as one long gap
  for (std::size_t k = 1; k < series.size(); ++k) {
    const double gap = series[k].t - series[k - 1].t;
    if (std::fabs(gap - T.interval) > 1e-6 * T.interval) {
      char b[160];
      std::snprintf(b, sizeof b, "%.4g s after the previous snapshot, the others %.4g s apart", gap,
                    T.interval);
      throw std::runtime_error(series[k].path + ": snapshots are not evenly spaced in time (" + b +
                               "; one missing?)");
    }
  }
  std::map<long, std::size_t> index;
  std::vector<double> start;  // positions of the first snapshot, along the component
  for (std::size_t k = 0; k < series.size(); ++k) {
    const snapshots::Snapshot s = snapshots::read_vtu(series[k].path, id_name, displacement);
    if (k == 0) {
      for (std::size_t i = 0; i < s.id.size(); ++i) {
        if (!index.emplace(s.id[i], i).second)
          throw std::runtime_error(series[k].path + ": id " + std::to_string(s.id[i]) + " twice");
        T.line.id.push_back(s.id[i]);
        T.line.z.push_back(s.position[i][2]);
        start.push_back(s.position[i][component]);
      }
      T.line.u.assign(s.id.size(), std::vector<double>(series.size(), 0.0));
      T.z_min = s.bounds[4];
      T.z_max = s.bounds[5];
      double largest = 0;
      for (double b : s.bounds) largest = std::fmax(largest, std::fabs(b));
      T.position_resolution = largest * s.position_epsilon;
      for (double r : s.radius) T.radius = std::fmax(T.radius, r);
    } else if (s.id.size() != T.line.id.size()) {
      throw std::runtime_error(series[k].path + ": " + std::to_string(s.id.size()) +
                               " spheres, the first snapshot " +
                               std::to_string(T.line.id.size()));
    }
    T.line.t.push_back(series[k].t);
    for (std::size_t i = 0; i < s.id.size(); ++i) {
      const auto it = index.find(s.id[i]);
      if (it == index.end())
        throw std::runtime_error(series[k].path + ": id " + std::to_string(s.id[i]) +
                                 " is not in the first snapshot");
      T.line.u[it->second][k] = displacement.empty()
                                    ? s.position[i][component] - start[it->second]
                                    : s.vector[i][component];
    }
  }
  // From positions, a displacement must stand well above the positions' rounding (LIGGGHTS writes
  // them as Float32: 6e-8 of their size, 60 nm at 1 m, more than the paper's 10 nm pulse).
  if (displacement.empty()) {
    double largest = 0;
    for (const auto &u : T.line.u)
      for (double x : u) largest = std::fmax(largest, std::fabs(x));
    if (largest < 100 * T.position_resolution) {
      char b[160];
      std::snprintf(b, sizeof b, "%.3g m, within 100 times the resolution of the stored positions (%.3g m)",
                    largest, T.position_resolution);
      throw std::runtime_error(series.front().path + ": the spheres move by at most " + b +
                               ": V cannot be read from positions; dump the displacement (compute "
                               "displace/atom) and pass its array with --displacement");
    }
  }
  return T;
}

}  // namespace series_traces

#endif
