// Phase velocity at one frequency from the displacement traces of the spheres along the line
// (docs/wave_analytic.md, "Dispersion"): a wave travelling up the sample has, at each height z, the
// spectrum U(w) exp(-i q(w) z), so the phase of each trace's Fourier component at w falls linearly
// with z at the slope q(w), whatever the pulse's shape; V_phase = w / q. Each trace is transformed
// over the direct wave only: from t = 0 until the wave reflected at the receiver wall could arrive,
// (2 H - z) / V_fast - T_pulse / 2 with V_fast an upper bound of the velocity (1.1 x the long-wave
// estimate), and only spheres whose direct pulse ends well inside that window are used (z from
// 2 D to H / 2). The phases are unwrapped along z (towards the advance the estimate predicts) and
// fitted by least squares. Pure, SI units.
#ifndef LIGGGHTS_ROUGH_WAVE_PHASE_VELOCITY_H
#define LIGGGHTS_ROUGH_WAVE_PHASE_VELOCITY_H

#include <cmath>
#include <string>
#include <vector>

#include "common/linear_fit.h"

namespace wave {

struct PhaseVelocity {
  double V = NAN, q = NAN, r2 = NAN;
  int spheres = 0;
  std::string why;  // empty when V has an answer
};

// t: frame times [s] (uniform); z[i], u[i][frame]: height and displacement of sphere i; f [Hz];
// H: transmitter-to-receiver distance [m]; V_estimate: long-wave velocity [m/s]; T_pulse [s].
inline PhaseVelocity phase_velocity(const std::vector<double> &t, const std::vector<double> &z,
                                    const std::vector<std::vector<double>> &u, double f, double H,
                                    double V_estimate, double T_pulse, double z_min) {
  PhaseVelocity out;
  if (t.size() < 3 || z.size() != u.size()) {
    out.why = "too few frames or traces";
    return out;
  }
  const double w = 2 * M_PI * f, dt = t[1] - t[0], V_fast = 1.1 * V_estimate;
  struct Point {
    double z, phase;
  };
  std::vector<Point> points;
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (z[i] < z_min || z[i] > 0.5 * H) continue;
    const double t_window = (2 * H - z[i]) / V_fast - 0.5 * T_pulse;
    // the direct pulse must have passed: slowest arrival (0.5 V) plus the pulse and as much again
    if (z[i] / (0.5 * V_estimate) + 2 * T_pulse > t_window) continue;
    double re = 0, im = 0;
    for (std::size_t k = 0; k < t.size() && t[k] <= t_window; ++k) {
      re += u[i][k] * std::cos(w * t[k]) * dt;
      im -= u[i][k] * std::sin(w * t[k]) * dt;
    }
    if (re == 0 && im == 0) continue;
    points.push_back({z[i], std::atan2(im, re)});
  }
  if (points.size() < 5) {
    out.why = "fewer than 5 spheres with the direct wave alone in their window (sample too short?)";
    return out;
  }
  // sorted by z, unwrapped towards the advance the long-wave estimate predicts, -w dz / V_estimate:
  // the line's spheres may be more than half a wavelength apart at high frequency (on the FCC line,
  // two layers), and the true advance is larger (the phase velocity falls with frequency) but within
  // pi of it while V_phase stays above V_estimate / (1 + V_estimate / (2 f dz))
  for (std::size_t i = 1; i < points.size(); ++i)
    for (std::size_t j = i; j > 0 && points[j].z < points[j - 1].z; --j)
      std::swap(points[j], points[j - 1]);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double expected = -w * (points[i].z - points[i - 1].z) / V_estimate;
    double step = points[i].phase - points[i - 1].phase;
    step -= 2 * M_PI * std::round((step - expected) / (2 * M_PI));
    points[i].phase = points[i - 1].phase + step;
  }
  const fit::Line line = fit::line(
      points, [](const Point &p) { return p.z; }, [](const Point &p) { return p.phase; });
  out.q = -line.slope();  // d(phase)/dz = -q
  out.spheres = static_cast<int>(points.size());
  out.r2 = line.r2();
  if (!(out.q > 0)) {
    out.why = "the phase does not fall with height (no wave travelling up at this frequency)";
    return out;
  }
  out.V = w / out.q;
  return out;
}

}  // namespace wave

#endif
