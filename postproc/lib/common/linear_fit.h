// Least-squares straight line y = a + b x through points, with the coefficient of determination R^2:
// the one fit of the wave tools (V_S,dL/dt from arrival times, the phase velocity from phases); and
// the median (Theil-Sen) line that tells the points off a line from it.
#ifndef LIGGGHTS_ROUGH_LINEAR_FIT_H
#define LIGGGHTS_ROUGH_LINEAR_FIT_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace fit {

struct Line {
  double cxx = 0, cxy = 0, cyy = 0;  // centred sums of squares and products
  double slope() const { return cxy / cxx; }
  double r2() const { return cyy > 0 ? cxy * cxy / (cxx * cyy) : NAN; }
};

// x(p), y(p): the coordinates of each point of `points`
template <class Points, class X, class Y>
Line line(const Points &points, X x, Y y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  const double n = static_cast<double>(points.size());
  for (const auto &p : points) {
    sx += x(p);
    sy += y(p);
    sxx += x(p) * x(p);
    sxy += x(p) * y(p);
    syy += y(p) * y(p);
  }
  return {sxx - sx * sx / n, sxy - sx * sy / n, syy - sy * sy / n};
}

// Theil-Sen line y = a + b x: b the median of the slopes between every two points of distinct x, a
// the median of y - b x. Unlike least squares it stands when up to 29 % of the points lie anywhere
// (its breakdown point, 1 - 1/sqrt 2), so the points off a line can be told from it. O(n^2) pairs:
// for the ~100 spheres of a wave's line. No answer (b NaN) for fewer than two distinct x.
struct MedianLine {
  double a = NAN, b = NAN;
};

template <class Points, class X, class Y>
MedianLine median_line(const Points &points, X x, Y y) {
  const auto median = [](std::vector<double> &v) {
    const std::size_t h = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + h, v.end());
    const double upper = v[h];
    if (v.size() % 2) return upper;
    return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + h));
  };
  std::vector<double> slopes;
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (x(points[j]) != x(points[i]))
        slopes.push_back((y(points[j]) - y(points[i])) / (x(points[j]) - x(points[i])));
  MedianLine m;
  if (slopes.empty()) return m;
  m.b = median(slopes);
  std::vector<double> a;
  for (const auto &p : points) a.push_back(y(p) - m.b * x(p));
  m.a = median(a);
  return m;
}

}  // namespace fit

#endif
