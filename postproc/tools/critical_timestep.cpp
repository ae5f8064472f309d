// critical-timestep: the critical time step of velocity Verlet for a saved state, 2 / omega_max,
// from the highest eigenfrequency of the linearised contact network (stability/system_matrix.h;
// translations and rotations, k_N and k_T of each contact at its current overlap, walls included),
// by Lanczos iteration (Spectra) on the sparse mass-normalised stiffness. Compared with the simple
// estimates sqrt(m / k_max) and the Rayleigh time. Writes one CSV row (--csv).
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsSolver.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/tool.h"
#include "study/material_source.h"
#include "packing/state_files.h"
#include "rough_law.h"
#include "stability/system_matrix.h"

namespace {

struct Options {
  std::string state, csv;
  double tangential_ratio = -1;
  double force_tolerance = -1;  // --force-tolerance: fail when a saved contact force leaves its law
  std::vector<std::pair<std::string, double>> checks;  // flags that repeat the state's manifest
};

int run(const Options &o) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string prefix = o.state;
  const rough::Material m = study::material_of_state(prefix);
  const std::string source = prefix + ".manifest.toml";
  for (const auto &[flag, value] : o.checks) {
    const double known = flag == "--S_q"    ? m.S_q
                         : flag == "--G_p"  ? m.G_p
                         : flag == "--nu_p" ? m.nu_p
                                            : m.rho_p;
    study::agree(flag, value, known, source);
  }
  const double G = m.G_p, nu = m.nu_p, rho = m.rho_p, E_star = m.E_star();
  // The law of each pair of atom types (a spread of roughness: roughness types 1..n, walls n + 1).
  const int n_types = static_cast<int>(m.roughness_types().S_q.size());
  std::vector<rough::Stages> pair_law(n_types * n_types), wall_law(n_types);
  for (int i = 1; i <= n_types; ++i) {
    wall_law[i - 1] = m.stages_type_wall(i);
    for (int j = 1; j <= n_types; ++j) pair_law[(i - 1) * n_types + (j - 1)] = m.stages_types(i, j);
  }
  const double ratio = o.tangential_ratio >= 0 ? o.tangential_ratio : m.k_T_ratio();
  const packing::SavedState st = packing::read_saved_state(prefix);

  std::map<long, int> index;
  std::vector<stability::Body> bodies;
  std::vector<int> type_of;
  for (const auto &p : st.particles) {
    if (p.type < 1 || p.type > n_types)
      throw std::runtime_error(prefix + ".atoms.dump: sphere " + std::to_string(p.id) + " has type " +
                               std::to_string(p.type) + ", but " + source + " gives " +
                               std::to_string(n_types) + " roughness type(s)");
    type_of.push_back(p.type);
    index[p.id] = static_cast<int>(bodies.size());
    bodies.push_back({p.mass, 0.4 * p.mass * p.radius * p.radius, p.radius});
  }
  const auto body = [&](long id) {
    auto it = index.find(id);
    if (it == index.end())
      throw std::runtime_error(prefix + ": contact names sphere " + std::to_string(id) +
                               ", not in the atoms dump");
    return it->second;
  };
  std::vector<stability::Spring> springs;
  double k_max = 0, force_error = 0;
  for (const auto &c : st.pairs) {
    stability::Spring s;
    s.i = body(c.a);
    s.j = body(c.b);
    const auto l = packing::branch(c, st.box);
    const double len = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    if (!(len > 0) || !(c.delta > 0))
      throw std::runtime_error(prefix + ".contacts.dump: a contact with no overlap or no length");
    for (int k = 0; k < 3; ++k) s.n[k] = l[k] / len;
    const double Ri = bodies[s.i].radius, Rj = bodies[s.j].radius;
    s.r_i = Ri, s.r_j = Rj;
    const rough::NormalContact law = rough::normal_contact(
        pair_law[(type_of[s.i] - 1) * n_types + (type_of[s.j] - 1)], E_star, Ri * Rj / (Ri + Rj),
        c.delta);
    s.k_N = law.k_N;
    // the saved force against the law of the contact's types (the check that LIGGGHTS used them)
    force_error = std::fmax(force_error, std::fabs(packing::normal_force(c, l) / law.N - 1.0));
    s.k_T = ratio * s.k_N;
    s.geometric = packing::normal_force(c, l) / len;
    k_max = std::fmax(k_max, s.k_N);
    springs.push_back(s);
  }
  for (const auto &w : st.walls) {
    stability::Spring s;
    s.i = body(w.particle);
    const double z = st.particles[s.i].x[2];
    s.n = {0, 0, z - st.box.z_bottom < st.box.z_top - z ? -1.0 : 1.0};
    s.r_i = bodies[s.i].radius;
    if (!(w.delta > 0)) continue;  // a wall force with no overlap left (rounding): no spring
    s.k_N =
        rough::normal_contact(wall_law[type_of[s.i] - 1], E_star, bodies[s.i].radius, w.delta).k_N;
    s.k_T = ratio * s.k_N;
    k_max = std::fmax(k_max, s.k_N);
    springs.push_back(s);
  }
  if (springs.empty()) throw std::runtime_error(prefix + ": no contacts");
  const Eigen::SparseMatrix<double> A = stability::normalised_stiffness(bodies, springs);
  Spectra::SparseSymMatProd<double> op(A);
  const int n = A.rows();
  Spectra::SymEigsSolver<Spectra::SparseSymMatProd<double>> eigs(op, 1, std::min(n, 30));
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestAlge, 10000, 1e-12);
  if (eigs.info() != Spectra::CompInfo::Successful)
    throw std::runtime_error("the eigenvalue iteration did not converge");
  const double omega_max = std::sqrt(eigs.eigenvalues()[0]);
  const double dt_crit = 2.0 / omega_max;
  double m_min = HUGE_VAL, R_min = HUGE_VAL;
  for (const auto &b : bodies) m_min = std::fmin(m_min, b.mass), R_min = std::fmin(R_min, b.radius);
  const double dt_simple = std::sqrt(m_min / k_max);
  const double dt_rayleigh = M_PI * R_min * std::sqrt(rho / G) / (0.1631 * nu + 0.8766);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("critical-timestep %s: %zu spheres, %zu contacts (%zu wall), %d DOF\n",
              prefix.c_str(), bodies.size(), springs.size(), st.walls.size(), n);
  std::printf(
      "  omega_max %.6g rad/s (f_max %.6g Hz): critical time step of velocity Verlet 2/omega_max = "
      "%.6g s\n",
      omega_max, omega_max / (2 * M_PI), dt_crit);
  std::printf(
      "  sqrt(m/k_max) = %.6g s (%.3f x critical), Rayleigh time = %.6g s (%.3f x critical); %.2f "
      "s\n",
      dt_simple, dt_simple / dt_crit, dt_rayleigh, dt_rayleigh / dt_crit, seconds);
  std::printf("  sphere contact forces against the law of their %d roughness type(s): max |N/N_law - 1| = %.3g\n",
              n_types, force_error);
  if (!o.csv.empty()) {
    FILE *f = std::fopen(o.csv.c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + o.csv);
    std::fprintf(f,
                 "state,spheres,contacts,dof,omega_max,dt_critical,dt_sqrt_m_over_k,dt_rayleigh,"
                 "seconds,roughness_types,force_law_error\n%s,%zu,%zu,%d,%.9g,%.9g,%.9g,%.9g,%.3f,%d,%.3g\n",
                 prefix.c_str(), bodies.size(), springs.size(), n, omega_max, dt_crit, dt_simple,
                 dt_rayleigh, seconds, n_types, force_error);
    std::fclose(f);
  }
  if (o.force_tolerance >= 0 && !(force_error <= o.force_tolerance)) {
    std::printf("  FAIL: a saved contact force differs from the law of its types by %.3g (tolerance %.3g)\n",
                force_error, o.force_tolerance);
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "critical-timestep: highest eigenfrequency of a saved state's contact network (6 DOF per "
      "sphere, walls\n"
      "included) and the critical time step 2/omega_max of velocity Verlet, beside sqrt(m/k_max) "
      "and the\n"
      "Rayleigh time. Material and S_q of spheres and walls: the state's manifest."};
  app.name("critical-timestep");
  Options o;
  app.add_option("--state", o.state, "prefix of the saved state")->required();
  app.add_option("--csv", o.csv, "write the figures as one CSV row");
  app.add_option("--force-tolerance", o.force_tolerance,
                 "fail (exit 1) when a saved sphere contact's normal force differs from the law of "
                 "its two roughness types by more than this (relative)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--tangential-ratio", o.tangential_ratio,
                 "k_T / k_N (default: Eq. 15 of the material)")
      ->check(CLI::Range(0.0, 10.0));
  for (const char *flag : {"--S_q", "--G_p", "--nu_p", "--rho_p"})
    app.add_option_function<double>(
        flag, [&o, flag](double v) { o.checks.emplace_back(flag, v); },
        "checked against the state's manifest");
  return tool::run(app, argc, argv, [&] { return run(o); });
}
