// How far one recorded signal is from a reference one (the receiver stress of a run at a coarser
// time step against the finest step, bench/timestep_sweep.sh): the other signal is interpolated
// linearly onto the reference's record times within the span both cover, and the difference is
// measured relative to the reference's peak magnitude, as an RMS and as the largest value.
#ifndef LIGGGHTS_ROUGH_WAVE_SIGNAL_DIFFERENCE_H
#define LIGGGHTS_ROUGH_WAVE_SIGNAL_DIFFERENCE_H

#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "wave/series.h"

namespace wave {

struct SignalDifference {
  double rms = 0;  // RMS of (other - reference) / max |reference| over the common span [-]
  double max = 0;  // largest |other - reference| / max |reference| [-]
  std::size_t points = 0;
  double t_end = 0;  // end of the common span [s]
};

inline SignalDifference signal_difference(const Series &ref, const Series &other) {
  if (ref.t.size() < 2 || other.t.size() < 2)
    throw std::runtime_error("signal difference: each signal needs at least 2 records");
  double peak = 0;
  for (double y : ref.y) peak = std::fmax(peak, std::fabs(y));
  if (!(peak > 0))
    throw std::runtime_error("signal difference: the reference signal is zero throughout");
  SignalDifference d;
  double sum2 = 0;
  for (std::size_t i = 0; i < ref.t.size(); ++i) {
    const double t = ref.t[i];
    if (t < other.t.front() || t > other.t.back()) continue;
    const double e = (value_at(other, t) - ref.y[i]) / peak;
    sum2 += e * e;
    d.max = std::fmax(d.max, std::fabs(e));
    d.t_end = t;
    ++d.points;
  }
  if (d.points == 0)
    throw std::runtime_error("signal difference: the two records do not overlap in time");
  d.rms = std::sqrt(sum2 / d.points);
  return d;
}

}  // namespace wave

#endif
