// Measures of a saved packing state from plain structs (no VTK, no LIGGGHTS): Love-Weber stress
// tensor, wall stresses, void ratio, coordination numbers, force statistics, quasi-static measures.
// Stresses are compressive positive [Pa]. Definitions in docs/packing_measures.md.
#ifndef LIGGGHTS_ROUGH_STATE_MEASURES_H
#define LIGGGHTS_ROUGH_STATE_MEASURES_H

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

namespace packing {

struct Particle {
  long id;
  double x[3], v[3], radius, mass;
  int type = 1;  // atom type (1..n: roughness types; decks/include/roughness_types.liggghts)
};
struct PairContact {  // force on particle `a` from `b`
  long a, b;
  double xa[3], xb[3], f[3], delta;
};
struct WallContact {  // force on the particle from the wall
  long particle;
  double f[3], delta;
};
struct Box {
  double lx, ly, z_bottom, z_top;  // periodic in x and y, walls at z_bottom and z_top
};

struct StateMeasures {
  std::array<std::array<double, 3>, 3>
      sigma{};  // Love-Weber, particle-particle and particle-wall [Pa]
  double sigma_wall_bottom = 0, sigma_wall_top = 0;  // wall force / area [Pa]
  double void_ratio = 0, solid_fraction = 0;
  double C_N = 0;                   // 2 (pair contacts) / particles, all particles
  double C_N_without_rattlers = 0;  // same after removing rattlers (see measure_state), iterated
  double rattler_fraction = 0;
  double fraction_12 = 0;             // particles with 12 or more particle contacts
  double fraction_12_interior = 0;    // the same among particles without a wall contact
  double mean_N = 0, max_N = 0;       // particle-particle normal force [N]
  double kinetic_energy = 0;          // [J]
  double kinetic_energy_ratio = 0;    // KE / sum over contacts of N delta / 2
  double unbalanced_force_ratio = 0;  // mean |net contact force| / mean contact force
  long particles = 0, pair_contacts = 0, wall_contacts = 0;
};

inline double minimum_image(double d, double L) {
  return d - L * std::round(d / L);
}

// Branch vector from a to b (minimum image in the periodic x and y) and the normal force it
// carries.
inline std::array<double, 3> branch(const PairContact &c, const Box &box) {
  return {minimum_image(c.xb[0] - c.xa[0], box.lx), minimum_image(c.xb[1] - c.xa[1], box.ly),
          c.xb[2] - c.xa[2]};
}
inline double normal_force(const PairContact &c, const std::array<double, 3> &l) {
  const double len = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
  return -(c.f[0] * l[0] + c.f[1] * l[1] + c.f[2] * l[2]) /
         len;  // repulsive: f on a points away from b
}

// rattler_contacts: a particle with fewer contacts (walls included) is a rattler; 2 by default (a
// frictional sphere needs at least two to be held), 4 is the frictionless criterion (d + 1).
inline StateMeasures measure_state(const std::vector<Particle> &particles,
                                   const std::vector<PairContact> &pairs,
                                   const std::vector<WallContact> &walls, const Box &box,
                                   int rattler_contacts = 2) {
  if (particles.empty()) throw std::invalid_argument("state has no particles");
  if (!(box.lx > 0 && box.ly > 0 && box.z_top > box.z_bottom))
    throw std::invalid_argument("state box is degenerate");
  StateMeasures m;
  const double area = box.lx * box.ly, V = area * (box.z_top - box.z_bottom);
  std::map<long, std::size_t> index;
  for (std::size_t i = 0; i < particles.size(); ++i) index[particles[i].id] = i;
  const auto at = [&](long id) {
    auto it = index.find(id);
    if (it == index.end())
      throw std::invalid_argument("contact refers to unknown particle id " + std::to_string(id));
    return it->second;
  };
  std::vector<int> contacts(particles.size(), 0), pair_count(particles.size(), 0),
      wall_count(particles.size(), 0);
  std::vector<std::array<double, 3>> net(particles.size(), {0, 0, 0});
  double virial[3][3] = {{0}}, sum_N = 0, sum_work = 0;
  for (const PairContact &c : pairs) {
    const std::size_t a = at(c.a), b = at(c.b);
    const std::array<double, 3> l = branch(c, box);
    const double N = normal_force(c, l);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) virial[i][j] -= c.f[i] * l[j];
    for (int i = 0; i < 3; ++i) net[a][i] += c.f[i], net[b][i] -= c.f[i];
    ++contacts[a], ++contacts[b], ++pair_count[a], ++pair_count[b];
    sum_N += N;
    sum_work += 0.5 * N * c.delta;
    m.max_N = std::max(m.max_N, N);
  }
  double F_bottom = 0, F_top = 0;
  for (const WallContact &w : walls) {
    const std::size_t p = at(w.particle);
    const Particle &q = particles[p];
    // Branch vector from the centre to the contact point on the flat wall nearest to the particle.
    const bool bottom = (q.x[2] - box.z_bottom) < (box.z_top - q.x[2]);
    const double lz = (bottom ? box.z_bottom : box.z_top) - q.x[2];
    for (int i = 0; i < 3; ++i) virial[i][2] -= w.f[i] * lz;
    for (int i = 0; i < 3; ++i) net[p][i] += w.f[i];
    ++contacts[p], ++wall_count[p];
    (bottom ? F_bottom : F_top) += w.f[2];
    sum_work += 0.5 * std::fabs(w.f[2]) * w.delta;
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.sigma[i][j] = virial[i][j] / V;
  m.sigma_wall_bottom = F_bottom / area;  // the bottom wall pushes up on the particles
  m.sigma_wall_top = -F_top / area;
  double V_solid = 0, sum_net = 0;
  long interior = 0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Particle &q = particles[i];
    V_solid += 4.0 / 3.0 * M_PI * q.radius * q.radius * q.radius;
    m.kinetic_energy += 0.5 * q.mass * (q.v[0] * q.v[0] + q.v[1] * q.v[1] + q.v[2] * q.v[2]);
    sum_net += std::sqrt(net[i][0] * net[i][0] + net[i][1] * net[i][1] + net[i][2] * net[i][2]);
    if (pair_count[i] >= 12) m.fraction_12 += 1;
    if (wall_count[i] == 0) {
      ++interior;
      if (pair_count[i] >= 12) m.fraction_12_interior += 1;
    }
  }
  const double n = particles.size();
  m.particles = particles.size();
  m.pair_contacts = pairs.size();
  m.wall_contacts = walls.size();
  m.solid_fraction = V_solid / V;
  m.void_ratio = V / V_solid - 1.0;
  m.C_N = 2.0 * pairs.size() / n;
  m.fraction_12 /= n;
  m.fraction_12_interior = interior ? m.fraction_12_interior / interior : 0;
  m.mean_N = pairs.empty() ? 0 : sum_N / pairs.size();
  m.kinetic_energy_ratio = sum_work > 0 ? m.kinetic_energy / sum_work : 0;
  m.unbalanced_force_ratio = m.mean_N > 0 ? (sum_net / n) / m.mean_N : 0;

  // Rattlers: fewer than rattler_contacts contacts (walls included); removing one can make a
  // neighbour one.
  // (each sphere's partners, one entry per contact: a paper-scale state has some 1,500 rattlers
  // among 35,201 spheres, and a scan of every contact per removal took 12 s)
  std::vector<std::vector<std::size_t>> partners(particles.size());
  for (const PairContact &c : pairs) {
    const std::size_t a = at(c.a), b = at(c.b);
    partners[a].push_back(b);
    partners[b].push_back(a);
  }
  std::vector<char> rattler(particles.size(), 0);
  std::vector<int> live(contacts);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < particles.size(); ++i)
      if (!rattler[i] && live[i] < rattler_contacts) {
        rattler[i] = 1, changed = true;
        for (std::size_t j : partners[i])
          if (!rattler[j]) --live[j];
      }
  }
  long kept = 0, kept_contacts = 0;
  for (std::size_t i = 0; i < particles.size(); ++i) kept += !rattler[i];
  for (const PairContact &c : pairs) kept_contacts += !rattler[at(c.a)] && !rattler[at(c.b)];
  m.rattler_fraction = 1.0 - kept / n;
  m.C_N_without_rattlers = kept ? 2.0 * kept_contacts / kept : 0;
  return m;
}

}  // namespace packing

#endif
