// packing-state: measures of a state saved by decks/include/save_state.liggghts, as CSV, and the
// equilibrium check of the preparation issue (every principal stress within a tolerance of sigma',
// quasi-static).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "common/tool.h"

#include "common/keyvalue.h"
#include "common/dump_reader.h"
#include "packing/state_files.h"
#include "packing/state_measures.h"
#include "study/manifest.h"

int main(int argc, char **argv) {
  CLI::App app{
      "packing-state: measures of a saved state (PREFIX.atoms.dump, .contacts.dump, .walls.txt of\n"
      "decks/include/save_state.liggghts; docs/packing_measures.md) and its equilibrium check.\n"
      "Exit 0 ok, 1 check failed, 2 bad input."};
  app.name("packing-state");
  std::string prefix, summary, forces, label, acceptance;
  double target = -1, tol = 0.01, max_unbalanced = 1e-3, max_ke = 1e-4;
  std::vector<double> ratios;  // --ratios: sigma_x / sigma_z, sigma_y / sigma_z
  int rattler_contacts = 2;
  app.add_option("--state", prefix, "prefix of the saved state")->required();
  app.add_option("--sigma", target, "check equilibrium at this isotropic stress [Pa]")
      ->check(CLI::PositiveNumber);
  app.add_option("--ratios", ratios,
                 "with --sigma (the mean stress): sigma_x / sigma_z and sigma_y / sigma_z "
                 "(stress.ratios; default 1 1)")
      ->expected(2)
      ->check(CLI::Range(0.2, 5.0));
  app.add_option("--tolerance", tol, "relative error allowed of every principal and wall stress")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--max-unbalanced", max_unbalanced, "largest net force / mean contact force")
      ->check(CLI::Range(0.0, 1e3));
  app.add_option("--max-ke-ratio", max_ke, "largest kinetic / elastic energy")
      ->check(CLI::Range(0.0, 1e3));
  app.add_option("--acceptance", acceptance,
                 "the stage's planned inputs (study-plan random-stage): sigma', limits and the "
                 "undamped hold (PREFIX.undamped.txt)");
  app.add_option("--summary", summary, "summary CSV (default PREFIX.summary.csv)");
  app.add_option("--forces", forces, "normal contact forces CSV (default PREFIX.forces.csv)");
  app.add_option("--label", label, "first cell of the summary (default PREFIX)");
  app.add_option("--rattler-contacts", rattler_contacts,
                 "rattlers: fewer contacts than this, removed repeatedly (4: frictionless)")
      ->check(CLI::Range(0, 12));
  if (const int status = tool::parse(app, argc, argv); status >= 0) return status;
  try {
    bool equilibrium = target > 0;
    if (!acceptance.empty()) {
      const toml::table t = study::parse_toml(acceptance);
      equilibrium = t["acceptance"]["equilibrium"].value_or(false);
      target = t["stress"]["mean"].value_or(0.0);
      const packing::StressRatios k = study::state_ratios(t, acceptance);
      ratios = {k.x, k.y};
      tol = t["acceptance"]["tolerance"].value_or(tol);
      max_unbalanced = t["acceptance"]["max_unbalanced"].value_or(max_unbalanced);
      // the deck's hold: the saved state kept its stresses over undamped steps (none when the study
      // leaves the check out, samples.undamped_check_steps = 0)
      if (equilibrium && t["acceptance"]["undamped_check"].value_or(true)) {
        if (!std::filesystem::exists(prefix + ".undamped.txt"))
          throw std::runtime_error(prefix + ".undamped.txt: no undamped hold was recorded, but " +
                                   acceptance + " asks for it (a state made with "
                                   "samples.undamped_check_steps = 0?)");
        const keyvalue::File held(prefix + ".undamped.txt");
        if (held.number("held") != 1)
          throw std::runtime_error(prefix +
                                   " does not hold sigma' = " + study::short_number(target) +
                                   " Pa without damping (" + prefix + ".undamped.txt)");
      }
    }
    if (label.empty()) label = prefix;
    if (summary.empty()) summary = prefix + ".summary.csv";
    if (forces.empty()) forces = prefix + ".forces.csv";
    const packing::SavedState st = packing::read_saved_state(prefix);
    const packing::Box &box = st.box;
    const auto &particles = st.particles;
    const auto &pairs = st.pairs;
    const auto &walls = st.walls;

    const packing::StateMeasures s =
        packing::measure_state(particles, pairs, walls, box, rattler_contacts);
    FILE *f = std::fopen(summary.c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + summary);
    std::fprintf(f,
                 "state,particles,pair_contacts,wall_contacts,sigma_xx,sigma_yy,sigma_zz,sigma_xy,"
                 "sigma_xz,sigma_yz,"
                 "sigma_wall_bottom,sigma_wall_top,void_ratio,solid_fraction,C_N,C_N_without_"
                 "rattlers,rattler_fraction,"
                 "fraction_12_contacts,fraction_12_interior,mean_N,max_N,kinetic_energy,kinetic_"
                 "energy_ratio,unbalanced_force_ratio\n");
    std::fprintf(f,
                 "%s,%ld,%ld,%ld,%.10g,%.10g,%.10g,%.6g,%.6g,%.6g,%.10g,%.10g,%.8g,%.8g,%.8g,%.8g,%"
                 ".6g,%.6g,%.6g,%.8g,%.8g,%.6g,%.6g,%.6g\n",
                 label.c_str(), s.particles, s.pair_contacts, s.wall_contacts, s.sigma[0][0],
                 s.sigma[1][1], s.sigma[2][2], s.sigma[0][1], s.sigma[0][2], s.sigma[1][2],
                 s.sigma_wall_bottom, s.sigma_wall_top, s.void_ratio, s.solid_fraction, s.C_N,
                 s.C_N_without_rattlers, s.rattler_fraction, s.fraction_12, s.fraction_12_interior,
                 s.mean_N, s.max_N, s.kinetic_energy, s.kinetic_energy_ratio,
                 s.unbalanced_force_ratio);
    std::fclose(f);
    if (FILE *g = std::fopen(forces.c_str(), "w")) {
      std::fprintf(g, "N\n");
      for (const auto &c : pairs)
        std::fprintf(g, "%.10g\n", packing::normal_force(c, packing::branch(c, box)));
      std::fclose(g);
    } else {
      throw std::runtime_error("cannot write " + forces);
    }
    std::printf(
        "%s: %ld spheres, e = %.4f, C_N = %.3f (%.3f without %.1f %% rattlers), %.2f %% with 12 "
        "contacts (%.2f %% of those off the walls)\n",
        label.c_str(), s.particles, s.void_ratio, s.C_N, s.C_N_without_rattlers,
        100 * s.rattler_fraction, 100 * s.fraction_12, 100 * s.fraction_12_interior);
    std::printf(
        "  sigma_xx %.6g  sigma_yy %.6g  sigma_zz %.6g  (contacts)  walls: bottom %.6g top %.6g  "
        "[Pa]\n",
        s.sigma[0][0], s.sigma[1][1], s.sigma[2][2], s.sigma_wall_bottom, s.sigma_wall_top);
    std::printf(
        "  kinetic energy %.3g J (ratio %.3g), unbalanced force ratio %.3g, mean N %.4g N\n",
        s.kinetic_energy, s.kinetic_energy_ratio, s.unbalanced_force_ratio, s.mean_N);
    if (!equilibrium) return 0;
    bool ok = true;
    // each principal stress against its own target (walls: sigma_z)
    packing::StressRatios k;
    if (!ratios.empty()) k = {ratios[0], ratios[1]};
    const std::array<double, 3> goal = packing::principal_stresses(target, k);
    const struct {
      const char *name;
      double value, target;
    } stresses[] = {{"sigma_xx", s.sigma[0][0], goal[0]},
                    {"sigma_yy", s.sigma[1][1], goal[1]},
                    {"sigma_zz", s.sigma[2][2], goal[2]},
                    {"sigma_wall_bottom", s.sigma_wall_bottom, goal[2]},
                    {"sigma_wall_top", s.sigma_wall_top, goal[2]}};
    for (const auto &p : stresses)
      if (std::fabs(p.value / p.target - 1.0) > tol) {
        std::printf("  FAIL %s = %.6g Pa is %.3g %% from its target %.6g Pa (tolerance %.3g %%)\n",
                    p.name, p.value, 100 * (p.value / p.target - 1), p.target, 100 * tol);
        ok = false;
      }
    if (s.unbalanced_force_ratio > max_unbalanced)
      std::printf("  FAIL unbalanced force ratio %.3g > %.3g\n", s.unbalanced_force_ratio,
                  max_unbalanced),
          ok = false;
    if (s.kinetic_energy_ratio > max_ke)
      std::printf("  FAIL kinetic energy ratio %.3g > %.3g\n", s.kinetic_energy_ratio, max_ke),
          ok = false;
    if (k.isotropic())
      std::printf("  equilibrium at sigma' = %.6g Pa: %s\n", target, ok ? "yes" : "NO");
    else
      std::printf("  equilibrium at sigma_x %.6g sigma_y %.6g sigma_z %.6g Pa (mean %.6g): %s\n",
                  goal[0], goal[1], goal[2], target, ok ? "yes" : "NO");
    return ok ? 0 : 1;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "packing-state: %s\n", e.what());
    return 2;
  }
}
