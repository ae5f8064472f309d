// The assembled stiffness of stability/system_matrix.h against the closed-form spectrum of a ring
// of spheres (a chain closed through the periodic boundary): axial waves omega^2 = 4 k_N/m
// sin^2(q/2); the transverse translation coupled with the rotation gives per wavenumber q the 2 x 2
// problem
//   [[2 (k_T + g)(1 - cos q), 2 k_T sin q], [2 k_T sin q, 2 k_T (1 + cos q)]] x = omega^2 diag(m,
//   I/r^2) x
// (g = N/l, geometric stiffness), derived in docs/critical_timestep.md.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "stability/system_matrix.h"

namespace {

double closed_form_omega_max(int N, double m, double r, double kN, double kT, double g) {
  const double I = 0.4 * m * r * r, mr = I / (r * r);
  double w2 = 0;
  for (int j = 0; j < N; ++j) {
    const double q = 2 * M_PI * j / N, c = std::cos(q), s = std::sin(q);
    w2 = std::fmax(w2, 4 * kN / m * std::pow(std::sin(q / 2), 2));
    // generalised 2 x 2 eigenproblem K x = w2 M x, M = diag(m, mr): eigenvalues of M^-1/2 K M^-1/2
    const double a = 2 * (kT + g) * (1 - c) / m, d = 2 * kT * (1 + c) / mr,
                 b = 2 * kT * s / std::sqrt(m * mr);
    w2 = std::fmax(w2, 0.5 * (a + d) + std::sqrt(0.25 * (a - d) * (a - d) + b * b));
  }
  return std::sqrt(w2);
}

TEST(SystemMatrix, RingMatchesClosedForm) {
  const int N = 24;
  const double m = 1.9e-5, r = 1.27e-3, kN = 2e6, kT = 0.8 * kN, g = 30.0;
  std::vector<stability::Body> bodies(N, {m, 0.4 * m * r * r, r});
  std::vector<stability::Spring> springs;
  for (int i = 0; i < N; ++i) {
    stability::Spring s;
    s.i = i;
    s.j = (i + 1) % N;
    s.n = {1, 0, 0};
    s.r_i = s.r_j = r;
    s.k_N = kN;
    s.k_T = kT;
    s.geometric = g;
    springs.push_back(s);
  }
  const Eigen::MatrixXd A = Eigen::MatrixXd(stability::normalised_stiffness(bodies, springs));
  EXPECT_NEAR((A - A.transpose()).norm(), 0.0, 1e-6 * A.norm());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A);
  const double omega = std::sqrt(es.eigenvalues().maxCoeff());
  EXPECT_NEAR(omega / closed_form_omega_max(N, m, r, kN, kT, g), 1.0, 1e-10);
  // rigid-body modes of a free ring: 3 translations and the rotation about the ring's axis
  // direction x
  int zero = 0;
  for (int k = 0; k < es.eigenvalues().size(); ++k)
    zero += std::fabs(es.eigenvalues()[k]) < 1e-6 * es.eigenvalues().maxCoeff();
  EXPECT_GE(zero, 4);
}

TEST(SystemMatrix, WallSpringIsOneSided) {
  // one sphere on a wall: normal mode sqrt(k_N/m); tangential + rotation 2 x 2 with
  // K = k_T [[1, -r], [-r, r^2]] (u, theta) -> omega^2 = k_T (1/m + r^2/I)
  const double m = 2e-5, r = 1e-3, kN = 1e6, kT = 0.9e6;
  std::vector<stability::Body> bodies{{m, 0.4 * m * r * r, r}};
  stability::Spring s;
  s.i = 0;
  s.n = {0, 0, -1};
  s.r_i = r;
  s.k_N = kN;
  s.k_T = kT;
  const Eigen::MatrixXd A = Eigen::MatrixXd(stability::normalised_stiffness(bodies, {s}));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A);
  EXPECT_NEAR(
      std::sqrt(es.eigenvalues().maxCoeff()) / std::sqrt(kT * (1 / m + r * r / (0.4 * m * r * r))),
      1.0, 1e-10);
  bool normal = false;
  for (int k = 0; k < 6; ++k)
    normal = normal || std::fabs(es.eigenvalues()[k] / (kN / m) - 1) < 1e-10;
  EXPECT_TRUE(normal);
}

}  // namespace
