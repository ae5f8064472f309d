// The stress dependence of a shear wave's velocity in the form of Roesler (1979) and Stokoe et al.
// (1985): V_S,zp = C sigma_z^a sigma_p^b sigma_o^c for a wave along z polarised along p, o the other
// lateral axis (a: propagation, b: polarisation, c: out of plane; docs/anisotropic_stress.md). Least
// squares on ln V over the measured waves. A set of states with one ratio pair determines only
// n = a + b + c (against sigma_z) and b - c (from the two polarisations); a and b apart need a
// second ratio pair (e.g. an isotropic study beside an anisotropic one): the fit says which it has.
#ifndef LIGGGHTS_ROUGH_STRESS_EXPONENTS_H
#define LIGGGHTS_ROUGH_STRESS_EXPONENTS_H

#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

namespace wave {

struct ShearWave {
  double sigma_z = 0, sigma_p = 0, sigma_o = 0;  // propagation, polarisation, out of plane [Pa]
  double V = 0;                                  // [m/s]
};

struct StressExponents {
  bool full = false;     // a, b, c determined; otherwise n and b_minus_c only
  bool has_b_minus_c = false;
  double a = NAN, b = NAN, c = NAN, n = NAN, b_minus_c = NAN;
  double rms = NAN;      // RMS residual of ln V (a relative scatter)
  int waves = 0;
};

inline StressExponents fit_stress_exponents(const std::vector<ShearWave> &w) {
  for (const auto &s : w)
    if (!(s.sigma_z > 0 && s.sigma_p > 0 && s.sigma_o > 0 && s.V > 0))
      throw std::invalid_argument("fit_stress_exponents: stresses and velocities must be > 0");
  StressExponents out;
  out.waves = static_cast<int>(w.size());
  const auto solve = [&](int columns, auto row) {
    Eigen::MatrixXd A(w.size(), columns);
    Eigen::VectorXd y(w.size());
    for (std::size_t i = 0; i < w.size(); ++i) {
      A.row(i) = row(w[i]);
      y(i) = std::log(w[i].V);
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    qr.setThreshold(1e-9);
    struct {
      bool ok;
      Eigen::VectorXd x;
      double rms;
    } r{qr.rank() == columns && static_cast<int>(w.size()) >= columns, {}, NAN};
    if (r.ok) {
      r.x = qr.solve(y);
      r.rms = std::sqrt((A * r.x - y).squaredNorm() / static_cast<double>(w.size()));
    }
    return r;
  };
  const auto full = solve(4, [](const ShearWave &s) {
    Eigen::RowVector4d r;
    r << 1.0, std::log(s.sigma_z), std::log(s.sigma_p), std::log(s.sigma_o);
    return r;
  });
  if (full.ok) {
    out.full = out.has_b_minus_c = true;
    out.a = full.x(1);
    out.b = full.x(2);
    out.c = full.x(3);
    out.n = out.a + out.b + out.c;
    out.b_minus_c = out.b - out.c;
    out.rms = full.rms;
    return out;
  }
  // one ratio pair: ln V = C + n ln sigma_z + m ln(sigma_p / sigma_o), m = (b - c) / 2
  const auto reduced = solve(3, [](const ShearWave &s) {
    Eigen::RowVector3d r;
    r << 1.0, std::log(s.sigma_z), std::log(s.sigma_p / s.sigma_o);
    return r;
  });
  if (reduced.ok) {
    out.n = reduced.x(1);
    out.b_minus_c = 2.0 * reduced.x(2);
    out.has_b_minus_c = true;
    out.rms = reduced.rms;
    return out;
  }
  // one stress: the two polarisations alone give b - c
  const auto polarisation = solve(2, [](const ShearWave &s) {
    Eigen::RowVector2d r;
    r << 1.0, std::log(s.sigma_p / s.sigma_o);
    return r;
  });
  if (polarisation.ok) {
    out.b_minus_c = 2.0 * polarisation.x(1);
    out.has_b_minus_c = true;
    out.rms = polarisation.rms;
    return out;
  }
  const auto slope = solve(2, [](const ShearWave &s) {
    Eigen::RowVector2d r;
    r << 1.0, std::log(s.sigma_z);
    return r;
  });
  if (slope.ok) {
    out.n = slope.x(1);
    out.rms = slope.rms;
  }
  return out;
}

}  // namespace wave

#endif
