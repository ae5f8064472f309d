// packing-state: measures of a state saved by decks/save_state.liggghts, as CSV, and the equilibrium
// check of the preparation issue (every principal stress within a tolerance of sigma', quasi-static).
#include <algorithm>
#include <cstdio>
#include <string>

#include "common/cli.h"
#include "common/dump_reader.h"
#include "packing/state_files.h"
#include "packing/state_measures.h"

namespace {

const char *usage = R"(usage: packing-state --state PREFIX [--sigma PA] [--tolerance REL] [--max-unbalanced R]
                     [--max-ke-ratio R] [--summary FILE] [--forces FILE] [--label TEXT] [--rattler-contacts N]
Reads PREFIX.atoms.dump, PREFIX.contacts.dump and PREFIX.walls.txt (decks/save_state.liggghts) and writes
  --summary (default PREFIX.summary.csv): one row of state measures (docs/packing_measures.md)
  --forces  (default PREFIX.forces.csv):  the particle-particle normal contact forces [N]
With --sigma, checks equilibrium: sigma_xx, sigma_yy, sigma_zz (contact tensor) and both wall stresses
within --tolerance (default 0.01) of sigma, unbalanced force ratio below --max-unbalanced (default 1e-3)
and kinetic energy ratio below --max-ke-ratio (default 1e-4). Rattlers: fewer than --rattler-contacts
contacts (default 2; 4 is the frictionless criterion), removed repeatedly. Exit 0 ok, 1 check failed, 2 bad input.
)";

}  // namespace

int main(int argc, char **argv) {
  try {
    const cli::Args a(argc, argv, {"state", "sigma", "tolerance", "max-unbalanced", "max-ke-ratio", "summary", "forces", "label", "rattler-contacts"});
    if (a.help()) return std::fputs(usage, stdout), 0;
    const std::string prefix = a.text("state");
    const packing::SavedState st = packing::read_saved_state(prefix);
    const packing::Box &box = st.box;
    const auto &particles = st.particles;
    const auto &pairs = st.pairs;
    const auto &walls = st.walls;

    const int rattler_contacts = static_cast<int>(a.number("rattler-contacts", 2.0, 0.0, 12.0));
    const packing::StateMeasures s = packing::measure_state(particles, pairs, walls, box, rattler_contacts);
    const std::string label = a.text("label", prefix);
    const std::string summary = a.text("summary", prefix + ".summary.csv");
    FILE *f = std::fopen(summary.c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + summary);
    std::fprintf(f, "state,particles,pair_contacts,wall_contacts,sigma_xx,sigma_yy,sigma_zz,sigma_xy,sigma_xz,sigma_yz,"
                    "sigma_wall_bottom,sigma_wall_top,void_ratio,solid_fraction,C_N,C_N_without_rattlers,rattler_fraction,"
                    "fraction_12_contacts,fraction_12_interior,mean_N,max_N,kinetic_energy,kinetic_energy_ratio,unbalanced_force_ratio\n");
    std::fprintf(f, "%s,%ld,%ld,%ld,%.10g,%.10g,%.10g,%.6g,%.6g,%.6g,%.10g,%.10g,%.8g,%.8g,%.8g,%.8g,%.6g,%.6g,%.6g,%.8g,%.8g,%.6g,%.6g,%.6g\n",
                 label.c_str(), s.particles, s.pair_contacts, s.wall_contacts, s.sigma[0][0], s.sigma[1][1], s.sigma[2][2], s.sigma[0][1],
                 s.sigma[0][2], s.sigma[1][2], s.sigma_wall_bottom, s.sigma_wall_top, s.void_ratio, s.solid_fraction, s.C_N,
                 s.C_N_without_rattlers, s.rattler_fraction, s.fraction_12, s.fraction_12_interior, s.mean_N, s.max_N, s.kinetic_energy, s.kinetic_energy_ratio,
                 s.unbalanced_force_ratio);
    std::fclose(f);
    const std::string forces = a.text("forces", prefix + ".forces.csv");
    if (FILE *g = std::fopen(forces.c_str(), "w")) {
      std::fprintf(g, "N\n");
      for (const auto &c : pairs) std::fprintf(g, "%.10g\n", packing::normal_force(c, packing::branch(c, box)));
      std::fclose(g);
    } else {
      throw std::runtime_error("cannot write " + forces);
    }
    std::printf("%s: %ld spheres, e = %.4f, C_N = %.3f (%.3f without %.1f %% rattlers), %.2f %% with 12 contacts (%.2f %% of those off the walls)\n", label.c_str(),
                s.particles, s.void_ratio, s.C_N, s.C_N_without_rattlers, 100 * s.rattler_fraction, 100 * s.fraction_12, 100 * s.fraction_12_interior);
    std::printf("  sigma_xx %.6g  sigma_yy %.6g  sigma_zz %.6g  (contacts)  walls: bottom %.6g top %.6g  [Pa]\n", s.sigma[0][0], s.sigma[1][1],
                s.sigma[2][2], s.sigma_wall_bottom, s.sigma_wall_top);
    std::printf("  kinetic energy %.3g J (ratio %.3g), unbalanced force ratio %.3g, mean N %.4g N\n", s.kinetic_energy, s.kinetic_energy_ratio,
                s.unbalanced_force_ratio, s.mean_N);
    if (!a.has("sigma")) return 0;
    const double target = a.required("sigma", 0.0, 1e12), tol = a.number("tolerance", 0.01, 0.0, 1.0);
    const double max_unbalanced = a.number("max-unbalanced", 1e-3, 0.0, 1e3), max_ke = a.number("max-ke-ratio", 1e-4, 0.0, 1e3);
    bool ok = true;
    const std::pair<const char *, double> stresses[] = {{"sigma_xx", s.sigma[0][0]}, {"sigma_yy", s.sigma[1][1]}, {"sigma_zz", s.sigma[2][2]},
                                                       {"sigma_wall_bottom", s.sigma_wall_bottom}, {"sigma_wall_top", s.sigma_wall_top}};
    for (const auto &p : stresses)
      if (std::fabs(p.second / target - 1.0) > tol) {
        std::printf("  FAIL %s = %.6g Pa is %.3g %% from sigma' = %.6g Pa (tolerance %.3g %%)\n", p.first, p.second, 100 * (p.second / target - 1),
                    target, 100 * tol);
        ok = false;
      }
    if (s.unbalanced_force_ratio > max_unbalanced) std::printf("  FAIL unbalanced force ratio %.3g > %.3g\n", s.unbalanced_force_ratio, max_unbalanced), ok = false;
    if (s.kinetic_energy_ratio > max_ke) std::printf("  FAIL kinetic energy ratio %.3g > %.3g\n", s.kinetic_energy_ratio, max_ke), ok = false;
    std::printf("  equilibrium at sigma' = %.6g Pa: %s\n", target, ok ? "yes" : "NO");
    return ok ? 0 : 1;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "packing-state: %s\n", e.what());
    return 2;
  }
}
