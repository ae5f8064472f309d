// The statistics benchmarks quote on a noisy, shared machine: the median of repeated timings (robust
// to the one run a neighbour slowed), and the spread around it.
#ifndef LIGGGHTS_ROUGH_SAMPLE_STATS_H
#define LIGGGHTS_ROUGH_SAMPLE_STATS_H

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace sample_stats {

// The median: the middle value, or the mean of the two middle values of an even count.
inline double median(std::vector<double> v, const std::string &what) {
  if (v.empty()) throw std::runtime_error(what + ": no values to take the median of");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace sample_stats

#endif
