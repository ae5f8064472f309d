// Energy balance of a wave run (docs/energy_balance.md): the energy the spheres hold, kinetic plus
// elastic, less the work the transmitter wall did on them. With no damping and no sliding it stays
// at zero in continuous time, so what remains measures the time integration (velocity Verlet's
// energy error and, above the critical step, its growth). Pure functions; SI units.
//   kinetic     K   = sum 1/2 m v^2 + 1/2 (2/5 m r^2) omega^2
//   normal      E_N = sum W(delta) of the rough law (rough::elastic_energy, Eqs. 5-7 integrated)
//   tangential  E_T : the incremental law F_T += -k_T v_t dt stores dE_T = -F_T . v_t dt = F_T .
//   dF_T / k_T
//                     = d(|F_T|^2) / (2 k_T) per contact (k_T from Eq. 15 at the current overlap),
//                     summed between records with 1/k_T averaged over the interval (trapezoid rule)
//   work        W   = -integral F_wall . dX over the transmitter's motion (F_wall: force on the
//   wall from
//                     the spheres), piecewise-cubic quadrature over the wall records (wall_work)
#ifndef LIGGGHTS_ROUGH_WAVE_ENERGY_BALANCE_H
#define LIGGGHTS_ROUGH_WAVE_ENERGY_BALANCE_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "wave/series.h"

namespace wave {

// Translational plus rotational kinetic energy of one solid sphere [J].
inline double sphere_kinetic_energy(double mass, double radius, const double v[3],
                                    const double omega[3]) {
  const double v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  const double w2 = omega[0] * omega[0] + omega[1] * omega[1] + omega[2] * omega[2];
  return 0.5 * mass * v2 + 0.5 * (0.4 * mass * radius * radius) * w2;
}

// One contact at one record, for the tangential account.
struct TangentialSample {
  std::uint64_t key = 0;  // identifies the contact across records
  double F_T2 = 0.0;      // |F_T|^2 [N^2]
  double k_T = 0.0;       // tangential stiffness at the record [N/m]
};

// Energy stored by the incremental tangential springs, followed from record to record. A contact
// seen for the first time brings F_T^2 / (2 k_T) (it starts from F_T = 0 within the interval); a
// contact that opens takes its energy with it, which is counted apart (`released`), since the
// balance then no longer closes by itself.
class TangentialAccount {
 public:
  void advance(const std::vector<TangentialSample> &now) {
    std::unordered_map<std::uint64_t, Entry> next;
    next.reserve(now.size());
    for (const TangentialSample &c : now) {
      if (!(c.k_T > 0.0) || !std::isfinite(c.F_T2))
        throw std::invalid_argument("tangential account: k_T must be > 0 and |F_T|^2 finite");
      Entry e;
      e.F_T2 = c.F_T2;
      e.inv_k = 1.0 / c.k_T;
      auto it = last_.find(c.key);
      if (it == last_.end()) {
        e.energy = 0.5 * c.F_T2 * e.inv_k;
        if (records_ > 0) ++opened_;
      } else {
        e.energy =
            it->second.energy + (c.F_T2 - it->second.F_T2) * 0.25 * (it->second.inv_k + e.inv_k);
        it->second.seen = true;
      }
      if (!next.emplace(c.key, e).second)
        throw std::invalid_argument("tangential account: a contact appears twice in one record");
    }
    for (const auto &kv : last_)
      if (!kv.second.seen) {
        released_ += kv.second.energy;
        ++closed_;
      }
    last_.swap(next);
    total_ = 0.0;
    for (const auto &kv : last_) total_ += kv.second.energy;
    ++records_;
  }
  double stored() const { return total_; }       // [J]
  double released() const { return released_; }  // energy of the contacts that opened [J]
  long opened() const { return opened_; }        // contacts that formed after the first record
  long closed() const { return closed_; }

 private:
  struct Entry {
    double F_T2 = 0.0, inv_k = 0.0, energy = 0.0;
    bool seen = false;
  };
  std::unordered_map<std::uint64_t, Entry> last_;
  double total_ = 0.0, released_ = 0.0;
  long opened_ = 0, closed_ = 0, records_ = 0;
};

// Work done on the spheres by a wall moving along X [J]: W(t_k) = -integral from 0 to t_k of F dX,
// F the force on the wall from the spheres along the motion. Over each interval between records
// F(t) and X(t) are the cubics through the four nearest records and F X' is integrated exactly
// (3-point Gauss-Legendre, degree 5), so the work is accurate to O(h^4) in the record spacing h:
// the trapezoid rule's (omega h)^2 / 12, 1.3e-5 of the wave's energy at h = 1e-7 s and 20 kHz,
// would hide the integrator's own error at small steps. With prepend_start the series starts at t =
// 0 with X = 0 and W = 0 (the pulse's start, which wall records do not hold), F there extrapolated
// by the same cubic.
struct WallRecord {
  double t = 0.0, X = 0.0, F = 0.0;
};

namespace detail {
// Value and derivative at x of the cubic through (xs[i], ys[i]), i = 0..3 (Lagrange form).
inline void cubic_at(const double xs[4], const double ys[4], double x, double &value,
                     double &slope) {
  value = 0.0;
  slope = 0.0;
  for (int i = 0; i < 4; ++i) {
    double l = 1.0, dl = 0.0, denom = 1.0;
    for (int j = 0; j < 4; ++j) {
      if (j == i) continue;
      denom *= xs[i] - xs[j];
      dl = dl * (x - xs[j]) + l;  // product rule, before l takes the new factor
      l *= x - xs[j];
    }
    value += ys[i] * l / denom;
    slope += ys[i] * dl / denom;
  }
}
}  // namespace detail

inline Series wall_work(std::vector<WallRecord> r, bool prepend_start) {
  for (std::size_t i = 1; i < r.size(); ++i)
    if (!(r[i].t > r[i - 1].t))
      throw std::invalid_argument("wall work: record times must increase");
  if (prepend_start) {
    if (r.size() < 4 || !(r[0].t > 0.0))
      throw std::invalid_argument("wall work: the start needs 4 records after t = 0");
    const double ts[4] = {r[0].t, r[1].t, r[2].t, r[3].t}, Fs[4] = {r[0].F, r[1].F, r[2].F, r[3].F};
    double F0, unused;
    detail::cubic_at(ts, Fs, 0.0, F0, unused);
    r.insert(r.begin(), WallRecord{0.0, 0.0, F0});
  }
  const std::size_t n = r.size();
  if (n < 4) throw std::invalid_argument("wall work: at least 4 records needed");
  Series out;  // W(t) at the records
  out.t.resize(n);
  out.y.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) out.t[i] = r[i].t;
  const double g = std::sqrt(0.6), gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0}, gx[3] = {-g, 0.0, g};
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::size_t first = i == 0 ? 0 : std::min(i - 1, n - 4);  // the 4 records around [i, i+1]
    double ts[4], Xs[4], Fs[4];
    for (int k = 0; k < 4; ++k) {
      ts[k] = r[first + k].t;
      Xs[k] = r[first + k].X;
      Fs[k] = r[first + k].F;
    }
    const double mid = 0.5 * (r[i].t + r[i + 1].t), half = 0.5 * (r[i + 1].t - r[i].t);
    double sum = 0.0;
    for (int q = 0; q < 3; ++q) {
      double F, dF, X, dX;
      detail::cubic_at(ts, Fs, mid + half * gx[q], F, dF);
      detail::cubic_at(ts, Xs, mid + half * gx[q], X, dX);
      sum += gw[q] * F * dX;
    }
    out.y[i + 1] = out.y[i] - half * sum;
  }
  return out;
}

}  // namespace wave

#endif
