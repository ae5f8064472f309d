// Arrival picking for the wave velocities (paper: Figs. 5-6; rules in README, "Picking rules").
// Every rule either returns a time or says why it cannot (no clear arrival, multiple peaks, record
// too short): it never guesses.
#ifndef LIGGGHTS_ROUGH_WAVE_PICKING_H
#define LIGGGHTS_ROUGH_WAVE_PICKING_H

#include <cmath>
#include <string>
#include <vector>

#include "common/linear_fit.h"
#include "wave/run_files.h"
#include "wave/spectrum.h"

namespace wave {

struct Pick {
  bool ok = false;
  double t = 0, value = 0;
  std::string why;  // reason when !ok
};

// Vertex of the parabola through samples i-1, i, i+1 (uniform spacing): sub-sample peak time and
// value.
inline void refine_peak(const Series &s, std::size_t i, double &t, double &y) {
  const double a = s.y[i - 1], b = s.y[i], c = s.y[i + 1];
  const double den = a - 2 * b + c;
  double shift = den != 0 ? 0.5 * (a - c) / den : 0.0;
  if (shift > 0.5) shift = 0.5;
  if (shift < -0.5) shift = -0.5;
  const double h = s.t[i + 1] - s.t[i];
  t = s.t[i] + shift * h;
  y = b - 0.25 * (a - c) * shift;
}

// the largest sign*y (sign = 0: |y|) with t in [from, to]; 0 when there is none above zero
inline double largest_along(const Series &s, int sign, double from, double to) {
  double largest = 0;
  for (std::size_t i = 0; i < s.t.size() && s.t[i] <= to; ++i)
    if (s.t[i] >= from) largest = std::fmax(largest, sign == 0 ? std::fabs(s.y[i]) : sign * s.y[i]);
  return largest;
}

struct PeakRule {
  double fraction = 0.5;  // a major peak reaches this fraction of the largest same-sign value
  double ambiguity_ratio = 0.95;  // another peak this close in height ...
  double ambiguity_window = 0.0;  // ... within this time of the first is "multiple peaks" [s]
  double t_from = -HUGE_VAL;      // search window [s]
  double t_to = HUGE_VAL;
  double neighbourhood = 0.0;  // a peak is the largest value within this time on either side [s]
};

// First local maximum of sign*y that reaches `fraction` of the largest sign*y after t_from.
// sign = 0: the sign of the first extremum of |y| that reaches the fraction of max |y|.
inline Pick first_major_peak(const Series &s, int sign, const PeakRule &rule) {
  Pick p;
  const std::size_t n = s.y.size();
  if (n < 5) {
    p.why = "fewer than 5 samples";
    return p;
  }
  const double largest = largest_along(s, sign, rule.t_from, rule.t_to);
  if (!(largest > 0)) {
    p.why = sign == 0 ? "the signal is zero" : "no peak of the expected sign";
    return p;
  }
  const double threshold = rule.fraction * largest;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (s.t[i] < rule.t_from) continue;
    if (s.t[i] > rule.t_to) break;
    const int sg = sign != 0 ? sign : (s.y[i] >= 0 ? 1 : -1);
    const double a = sg * s.y[i - 1], b = sg * s.y[i], c = sg * s.y[i + 1];
    if (!(b >= threshold && b >= a && b > c)) continue;
    // ripple on a broad peak is not a peak: the largest value within the neighbourhood on either
    // side
    bool largest_nearby = true;
    for (std::size_t j = i; j-- > 0 && s.t[i] - s.t[j] <= rule.neighbourhood && largest_nearby;)
      largest_nearby = sg * s.y[j] <= b;
    for (std::size_t j = i + 1; j < n && s.t[j] - s.t[i] <= rule.neighbourhood && largest_nearby;
         ++j)
      largest_nearby = sg * s.y[j] <= b;
    if (!largest_nearby) continue;
    if (i + 2 >= n) {
      p.why = "the first major peak is at the end of the record (record too short)";
      return p;
    }
    refine_peak(s, i, p.t, p.value);
    // time of a broad or rippled top: centroid of the samples within 10 % of the peak around it
    // (for a smooth symmetric peak this is the parabola's vertex; ripple on a flat top cannot move
    // it much)
    {
      std::size_t lo = i, hi = i;
      const double top = 0.9 * b;
      while (lo > 0 && sg * s.y[lo - 1] >= top) --lo;
      while (hi + 1 < n && sg * s.y[hi + 1] >= top) ++hi;
      if (hi - lo >= 4) {
        double sw = 0, st = 0;
        for (std::size_t q = lo; q <= hi; ++q) {
          const double w = sg * s.y[q] - top;
          sw += w;
          st += w * s.t[q];
        }
        if (sw > 0) p.t = st / sw;
      }
    }
    // multiple peaks: another same-sign local maximum of nearly the same height close by
    for (std::size_t j = i + 1; j + 1 < n && s.t[j] <= s.t[i] + rule.ambiguity_window; ++j) {
      const double bj = sg * s.y[j];
      if (bj >= sg * s.y[j - 1] && bj > sg * s.y[j + 1] && bj >= rule.ambiguity_ratio * b) {
        double dip = b;
        for (std::size_t q = i; q <= j; ++q) dip = std::fmin(dip, sg * s.y[q]);
        if (dip < rule.fraction * b) {
          p.why = "multiple peaks of similar height (" + std::to_string(s.t[i]) + " s and " +
                  std::to_string(s.t[j]) + " s)";
          return p;
        }
      }
    }
    p.ok = true;
    return p;
  }
  p.why = "no local maximum above the threshold";
  return p;
}

struct Velocity {
  bool ok = false;
  double V = 0, time = 0, distance = 0,
         quality = 0;       // quality: R^2 of a fit, normalised correlation
  double t_T = 0, t_R = 0;  // P-P: the picked peak times [s]
  int points = 0;
  std::string why, detail;
};

// V_P-P: first peak of the transmitter stress (searched while the wall moves, up to 1.5 pulse
// durations: later the reflections come back) to the first major peak of the same sign at the
// receiver, over the wall distance. A receiver peak below 5 % of the transmitter peak is no clear
// arrival.
inline Velocity peak_to_peak(const RunInfo &r, const WallSignals &w) {
  Velocity v;
  v.distance = r.length();
  PeakRule rule;
  rule.ambiguity_window = 0.5 / r.f;
  rule.neighbourhood = 0.25 / r.f;
  rule.t_to = 1.5 * r.T_pulse;
  const Pick T = first_major_peak(w.transmitter, 0, rule);
  if (!T.ok) {
    v.why = "transmitter: " + T.why;
    return v;
  }
  const int sign = T.value >= 0 ? 1 : -1;
  rule.t_from = T.t;
  rule.t_to = HUGE_VAL;
  const Pick R = first_major_peak(w.receiver, sign, rule);
  if (!R.ok) {
    v.why = "receiver: " + R.why;
    return v;
  }
  if (std::fabs(R.value) < 0.05 * std::fabs(T.value)) {
    v.why = "no clear arrival at the receiver (peak " + std::to_string(R.value) + " Pa against " +
            std::to_string(T.value) + " Pa sent)";
    return v;
  }
  // The arrival begins with a lobe of the transmitter's sign. A dispersed train's first lobe can be
  // weaker than half of its second, one period later: that second lobe then passes as the first
  // major peak and V comes out 10-12 % low (docs/paper/fit.md, rough RLP at 0.1 MPa on narrow
  // samples). It is recognised by the opposite-sign lobe between the two, larger than the pick: no
  // answer then. In 260 stored waves with a correct pick (paper-scale records included) the largest
  // opposite-sign excursion before the pick reached 0.36 of it, and 0.64-0.70 on four 6 D rough RLP
  // records whose receiver drifts slowly before the arrival (their picks within 0.72 % of the
  // paper-scale run); in the missed first lobes seen it was 2.3-5.2 times the pick.
  const double before = largest_along(w.receiver, -sign, T.t, R.t - rule.neighbourhood);
  if (before >= std::fabs(R.value)) {
    v.why = "receiver: a lobe of the opposite sign (" + std::to_string(-sign * before) +
            " Pa) comes before the first major peak (" + std::to_string(R.value) + " Pa at " +
            std::to_string(R.t) + " s): the arrival's first lobe is too weak to be picked";
    return v;
  }
  // An arrival's lobe passes: the receiver falls back below half of the pick within two pulse
  // periods. A receiver that drifts (a packing still creeping after a short re-seating: 180 Pa over
  // the first millisecond on a 7 D rough RLP state re-seated for 1 ms, docs/paper/fit.md) has
  // ripples on its ramp that pass for a major peak and give V twice too high; its "peak" does not
  // fall back: no answer then.
  const double passes_by = R.t + 2.0 / r.f;
  bool falls_back = false;
  for (std::size_t i = 0; i < w.receiver.t.size() && w.receiver.t[i] <= passes_by && !falls_back;
       ++i)
    falls_back = w.receiver.t[i] > R.t && sign * w.receiver.y[i] < 0.5 * std::fabs(R.value);
  if (!falls_back) {
    v.why = "receiver: the first major peak (" + std::to_string(R.value) + " Pa at " +
            std::to_string(R.t) +
            " s) does not fall back below half within two pulse periods: a drifting receiver, "
            "not an arrival";
    return v;
  }
  v.time = R.t - T.t;
  if (!(v.time > 0)) {
    v.why = "receiver peak before the transmitter peak";
    return v;
  }
  v.V = v.distance / v.time;
  v.ok = true;
  v.t_T = T.t;
  v.t_R = R.t;
  v.detail = "t_T " + std::to_string(T.t) + " s, t_R " + std::to_string(R.t) + " s";
  return v;
}

// Arrival (first major displacement maximum) of each sphere on the line.
struct Arrival {
  double z = 0, t = 0;
  long id = 0;
  bool on_line = true;  // false: more than half a period off the line of the others, left out
};

// V_dL/dt: least-squares slope of z against the arrival time of the displacement maxima of the
// spheres on the line between 10 % and 90 % of the wall distance (Fig. 5), without the maxima more
// than half a period off the median line of the others (below). Displacements follow X:
// positive first. With a velocity guess V_guess > 0 (the P-P value), a sphere at height z is
// searched only until the reflection from the receiver can reach it, T_pulse + (2 L - z) / V_guess.
// sign: of the maxima picked (1: the cosine pulse's positive displacement; 0: the first extremum of
// either sign, for series of runs whose pulse is not known).
inline Velocity line_slope(const RunInfo &r, const LineTraces &L, std::vector<Arrival> &arrivals,
                           double V_guess = 0, int sign = 1) {
  Velocity v;
  PeakRule rule;
  rule.ambiguity_window = 0.5 / r.f;
  rule.neighbourhood = 0.25 / r.f;
  int candidates = 0, failed = 0;
  std::string first_failure;
  for (std::size_t k = 0; k < L.id.size(); ++k) {
    const double rel = (L.z[k] - r.z_bottom) / r.length();
    if (rel < 0.1 || rel > 0.9) continue;
    ++candidates;
    Series s{L.t, L.u[k]};
    if (V_guess > 0) rule.t_to = r.T_pulse + (2 * r.length() - (L.z[k] - r.z_bottom)) / V_guess;
    const Pick p = first_major_peak(s, sign, rule);
    if (!p.ok) {
      if (failed++ == 0) first_failure = "sphere " + std::to_string(L.id[k]) + ": " + p.why;
      continue;
    }
    arrivals.push_back({L.z[k], p.t, L.id[k]});
  }
  v.points = static_cast<int>(arrivals.size());
  if (candidates < 4) {
    v.why = "fewer than 4 spheres on the line between 10 % and 90 % of the sample";
    return v;
  }
  if (failed > candidates / 5) {
    v.why = std::to_string(failed) + " of " + std::to_string(candidates) +
            " spheres without a clear maximum (" + first_failure + ")";
    return v;
  }
  // A maximum more than half a period of the pulse off the line through the others (the median,
  // Theil-Sen line, which the outliers do not pull) is closer to a neighbouring lobe's time than to
  // its own: the sphere's first lobe fell below the major-peak threshold, or a slow drift carried its
  // displacement past the arrival, and a later lobe was picked. Fitted with the others it moved
  // V_S,dL/dt by up to 6 % (one such sphere of 101, R^2 still 0.953) or took the answer away (seven
  // of 101, R^2 0.49), on stored 7 D rough RLP waves whose other maxima lie within 5 us of their line
  // (docs/arrival_picking.md). They are left out, and count with the spheres
  // without a clear maximum against the limit of a fifth. Not less than two record intervals, so
  // that a coarse record (a VTK series) keeps its sampling's scatter.
  const double step = L.t.size() > 1 ? (L.t.back() - L.t.front()) / (L.t.size() - 1) : 0.0;
  const double off_limit = std::fmax(0.5 / r.f, 2 * step);
  const fit::MedianLine median =
      fit::median_line(arrivals, [](const auto &a) { return a.z; }, [](const auto &a) { return a.t; });
  std::vector<Arrival> on_line;
  for (auto &a : arrivals) {
    a.on_line = !(std::fabs(a.t - (median.a + median.b * a.z)) > off_limit);
    if (a.on_line) on_line.push_back(a);
  }
  const int off = static_cast<int>(arrivals.size() - on_line.size());
  v.points = static_cast<int>(on_line.size());
  if (failed + off > candidates / 5) {
    v.why = std::to_string(failed) + " of " + std::to_string(candidates) +
            " spheres without a clear maximum and " + std::to_string(off) +
            " more than half a period off the line of the others";
    return v;
  }
  const fit::Line line = fit::line(
      on_line, [](const auto &a) { return a.t; }, [](const auto &a) { return a.z; });
  if (!(line.cxx > 0) || !(line.cyy > 0)) {
    v.why = "arrival times do not spread";
    return v;
  }
  v.V = line.slope();
  v.quality = line.r2();
  v.distance = r.length();
  v.time = v.distance / v.V;
  if (!(v.V > 0) || v.quality < 0.95) {
    v.why = "arrivals do not move away from the transmitter along a line (R^2 " +
            std::to_string(v.quality) + ")";
    return v;
  }
  v.ok = true;
  v.detail = std::to_string(v.points) + " spheres, R^2 " + std::to_string(v.quality);
  if (off > 0)
    v.detail += ", " + std::to_string(off) + " left out (more than half a period off the line)";
  return v;
}

// V_xc: lag of the largest cross-correlation of receiver and transmitter stresses, over the wall
// distance.
inline Velocity cross_correlation(const RunInfo &r, const WallSignals &w) {
  Velocity v;
  v.distance = r.length();
  const std::vector<double> c =
      correlate(w.transmitter.y, w.receiver.y);  // c[k] = sum_i T[i] R[i + k]
  double nt = 0, nr = 0;
  for (double x : w.transmitter.y) nt += x * x;
  for (double x : w.receiver.y) nr += x * x;
  if (!(nt > 0) || !(nr > 0)) {
    v.why = "a wall signal is zero";
    return v;
  }
  std::size_t best = 1;
  for (std::size_t k = 1; k + 1 < c.size(); ++k)
    if (c[k] > c[best]) best = k;
  v.quality = c[best] / std::sqrt(nt * nr);
  if (best < 1 || best + 1 >= c.size() || v.quality < 0.3) {
    v.why = "no clear correlation peak (normalised " + std::to_string(v.quality) + ")";
    return v;
  }
  Series lag;
  for (std::size_t k = best - 1; k <= best + 1; ++k) {
    lag.t.push_back(k * w.record_dt);
    lag.y.push_back(c[k]);
  }
  double peak = 0;
  refine_peak(lag, 1, v.time, peak);
  v.V = v.distance / v.time;
  v.ok = true;
  v.detail = "normalised correlation " + std::to_string(v.quality);
  return v;
}

}  // namespace wave

#endif
