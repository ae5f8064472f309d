// Least-squares straight line y = a + b x through points, with the coefficient of determination R^2:
// the one fit of the wave tools (V_S,dL/dt from arrival times, the phase velocity from phases).
#ifndef LIGGGHTS_ROUGH_LINEAR_FIT_H
#define LIGGGHTS_ROUGH_LINEAR_FIT_H

#include <cmath>
#include <cstddef>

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

}  // namespace fit

#endif
