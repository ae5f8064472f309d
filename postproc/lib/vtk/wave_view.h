// How the project shows a wave run (paraview-state for ParaView, wave-snapshots for the report): the
// colour range, the moments shown and the camera, in one place so that both pictures agree.
#ifndef LIGGGHTS_ROUGH_VTK_WAVE_VIEW_H
#define LIGGGHTS_ROUGH_VTK_WAVE_VIEW_H

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "common/csv_reader.h"
#include "vtk/snapshots.h"
#include "wave/pulse.h"
#include "wave/run_files.h"

namespace wave_view {

// The colour range is +- the largest |X(t)| of the transmitter's pulse (2A for the paper's cosine).
inline double pulse_peak(const wave::RunInfo &r) { return wave::pulse_of(r).peak(); }

// The run's V (dL/dt, else P-P, from PREFIX.velocity.csv), 0 without one.
inline double run_velocity(const wave::RunInfo &r) {
  const std::string path = r.prefix + ".velocity.csv";
  if (!std::filesystem::exists(path)) return 0;
  const csv::Table t(path);
  for (const char *method : {"dl-dt", "p-p"})
    for (std::size_t row = 0; row < t.rows(); ++row)
      if (t.text(row, "method") == method && t.text(row, "status") == "ok")
        return t.number(row, "V_m_per_s");
  return 0;
}

// The moment the pulse's peak (at T_pulse/2 at the transmitter) has travelled the fraction `along`
// of the sample at velocity V (run_velocity); without a V (0), that fraction of the series.
inline double moment(const wave::RunInfo &r, const std::vector<snapshots::Entry> &series,
                     double along, double V) {
  if (V > 0) return 0.5 * r.T_pulse + along * r.length() / V;
  return series.front().t + along * (series.back().t - series.front().t);
}

inline std::size_t nearest(const std::vector<snapshots::Entry> &series, double t) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < series.size(); ++k)
    if (std::fabs(series[k].t - t) < std::fabs(series[best].t - t)) best = k;
  return best;
}

// Camera across the sample: looking along -y from +y, x (the S-wave's polarisation) up, z to the
// right, parallel projection. The sample's length fills the width or its width the lower `fill` of
// the height, whichever binds (5 % margin); the view's centre sits (1 - fill)/2 of the height
// above the sample's, leaving the top for a legend.
struct Camera {
  double focal[3], position[3], up[3] = {1, 0, 0}, scale;
};
inline Camera across_sample(const snapshots::Snapshot &s, int width, int height, double fill) {
  double r_max = 0;
  for (double x : s.radius) r_max = std::fmax(r_max, x);
  const double *b = s.bounds;
  const double across = b[1] - b[0] + 2 * r_max, along = b[5] - b[4] + 2 * r_max;
  Camera c;
  c.scale = 1.05 * std::fmax(0.5 * along * height / width, across / (2 * fill));
  const double shift = (1 - fill) * c.scale;
  c.focal[0] = 0.5 * (b[0] + b[1]) + shift;
  c.focal[1] = 0.5 * (b[2] + b[3]);
  c.focal[2] = 0.5 * (b[4] + b[5]);
  for (int i = 0; i < 3; ++i) c.position[i] = c.focal[i];
  c.position[1] += 2 * along;
  return c;
}

}  // namespace wave_view

#endif
