// Global stiffness and mass of a saved packing, linearised about its static state (issue: critical
// time step from the system itself; docs/critical_timestep.md). Six degrees of freedom per sphere
// (u, theta); each contact contributes B^T D B with the relative displacement at the contact point
//   Delta = u_j - u_i + r_i [n]x theta_i + r_j [n]x theta_j       (walls: Delta = -u_i + r_i [n]x
//   theta_i)
// and D = k_N n n^T + (k_T + N/l)(I - n n^T) on the translations' part (N/l: the normal force
// turning with the centre line, sphere pairs only), k_T (I - n n^T) on the rotational part. The
// highest eigenfrequency is the largest eigenvalue of M^-1/2 K M^-1/2; velocity Verlet is stable
// for dt < 2 / omega_max.
#ifndef LIGGGHTS_ROUGH_SYSTEM_MATRIX_H
#define LIGGGHTS_ROUGH_SYSTEM_MATRIX_H

#include <Eigen/Sparse>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace stability {

struct Body {
  double mass = 0, inertia = 0, radius = 0;
};

struct Spring {               // one contact, linearised
  int i = -1, j = -1;         // body indices; j = -1 for a wall
  std::array<double, 3> n{};  // unit normal from i towards j (or the wall)
  double r_i = 0, r_j = 0;    // contact arms
  double k_N = 0, k_T = 0;    // tangent normal and tangential stiffness [N/m]
  double geometric = 0;       // N / l for sphere pairs [N/m]
};

// Lumped mass matrix diagonal: m for translations, I for rotations.
inline std::vector<double> mass_diagonal(const std::vector<Body> &bodies) {
  std::vector<double> d(6 * bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b)
    for (int k = 0; k < 3; ++k) d[6 * b + k] = bodies[b].mass, d[6 * b + 3 + k] = bodies[b].inertia;
  return d;
}

// Mass-normalised stiffness A = M^-1/2 K M^-1/2 (symmetric, positive semi-definite).
inline Eigen::SparseMatrix<double> normalised_stiffness(const std::vector<Body> &bodies,
                                                        const std::vector<Spring> &springs) {
  const int n_dof = static_cast<int>(6 * bodies.size());
  const std::vector<double> m = mass_diagonal(bodies);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(springs.size() * 144);
  for (const Spring &s : springs) {
    // B: 3 x 12 (or 3 x 6 for a wall), columns u_i, theta_i, u_j, theta_j
    double cross[3][3] = {
        {0, -s.n[2], s.n[1]}, {s.n[2], 0, -s.n[0]}, {-s.n[1], s.n[0], 0}};  // [n]x
    const int bodies_here = s.j >= 0 ? 2 : 1;
    double B[3][12] = {};
    for (int a = 0; a < 3; ++a) {
      B[a][a] = -1.0;
      for (int b = 0; b < 3; ++b) B[a][3 + b] = s.r_i * cross[a][b];
      if (bodies_here == 2) {
        B[a][6 + a] = 1.0;
        for (int b = 0; b < 3; ++b) B[a][9 + b] = s.r_j * cross[a][b];
      }
    }
    double Dt[3][3],
        Dr[3][3];  // on translations (with geometric stiffness), on the rotational part
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const double nn = s.n[a] * s.n[b], P = (a == b ? 1.0 : 0.0) - nn;
        Dr[a][b] = s.k_N * nn + s.k_T * P;
        Dt[a][b] = Dr[a][b] + s.geometric * P;
      }
    const int cols = 6 * bodies_here;
    const int body_of[2] = {s.i, s.j};
    for (int p = 0; p < cols; ++p)
      for (int q = 0; q < cols; ++q) {
        // K_pq = sum_ab B_ap D_ab B_bq; the geometric term acts between translations only
        const bool translations = (p % 6) < 3 && (q % 6) < 3;
        double v = 0;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) v += B[a][p] * (translations ? Dt[a][b] : Dr[a][b]) * B[b][q];
        if (v == 0.0) continue;
        const int gp = 6 * body_of[p / 6] + p % 6, gq = 6 * body_of[q / 6] + q % 6;
        t.emplace_back(gp, gq, v / std::sqrt(m[gp] * m[gq]));
      }
  }
  Eigen::SparseMatrix<double> A(n_dof, n_dof);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

}  // namespace stability

#endif
