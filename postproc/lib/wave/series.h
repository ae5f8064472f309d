// A recorded signal y(t) (times increasing) and its value between records, shared by the readers of
// the wave runs and the analyses that compare or integrate signals.
#ifndef LIGGGHTS_ROUGH_WAVE_SERIES_H
#define LIGGGHTS_ROUGH_WAVE_SERIES_H

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace wave {

struct Series {
  std::vector<double> t, y;
};

// y at time `at` by linear interpolation between the neighbouring records; the nearest end outside
// them.
inline double value_at(const Series &s, double at) {
  if (s.t.empty()) throw std::invalid_argument("series: no records");
  if (at <= s.t.front()) return s.y.front();
  if (at >= s.t.back()) return s.y.back();
  const std::size_t hi = std::lower_bound(s.t.begin(), s.t.end(), at) - s.t.begin();
  const double w = (at - s.t[hi - 1]) / (s.t[hi] - s.t[hi - 1]);
  return s.y[hi - 1] + w * (s.y[hi] - s.y[hi - 1]);
}

}  // namespace wave

#endif
