// rough-law: the rough-surface force law (contact_models/rough_law.h) on the command line, and the
// checks of LIGGGHTS output against it used by the tests and the contact demo.
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/tool.h"
#include "common/table_reader.h"
#include "packing/fcc_prestress.h"
#include "rough_law.h"
#include "study/material_source.h"

namespace {

// Every option of every command, declared once in main().
struct Options {
  std::string study = study::paper_study(), partner = "sphere", model = "rough", file, out,
              form = "incremental";
  double E = -1, nu = -2, D = -1, density = -1, S_q = 0, k1 = rough::default_delta_1_coefficient,
         k2 = rough::default_delta_2_coefficient;
  double cavarretta_delta_2 = -1, delta_min = 0, delta_max = 0, tolerance = -1, mu = 0,
         damping_ratio = 0, approach_speed = 0;
  double sigma = 0, N = 0;
  int points = 50, stages_required = 3, layers_z = 0, layers_xy = 4;
  long show_every = 0;
};

struct Contact {
  rough::Stages stages;
  double E_star, R_star, nu, D, density;
};

Contact contact_from(const Options &o) {
  Contact c;
  // defaults: the material of --study (the paper's study file unless given)
  const rough::Material m = study::material_of_study(o.study, 0.0);
  const double E = o.E > 0 ? o.E : m.E_p();
  c.nu = o.nu > -2 ? o.nu : m.nu_p;
  c.D = o.D > 0 ? o.D : m.D;
  c.density = o.density > 0 ? o.density : m.rho_p;
  const std::string &partner = o.partner;
  const double S_q_star =
      rough::combined_roughness(o.S_q, o.S_q);  // two surfaces of the same roughness
  if (o.model == "rough") {
    c.stages = rough::paper_stages(S_q_star, o.k1, o.k2);
  } else {
    if (o.cavarretta_delta_2 < 0)
      throw tool::UsageError(
          "--model rough/cavarretta needs --cavarretta-delta-2 M (delta_2 of Eq. 8)");
    c.stages = rough::cavarretta_stages(S_q_star, o.cavarretta_delta_2);
  }
  c.E_star = rough::effective_modulus(E, c.nu, E, c.nu);
  c.R_star = partner == "wall" ? rough::effective_radius(c.D / 2)
                               : rough::effective_radius(c.D / 2, c.D / 2);
  return c;
}

void print_stages(const Contact &c) {
  const rough::Stages &s = c.stages;
  std::printf("S_q* = %.6g m  E* = %.6g Pa  R* = %.6g m\n", s.S_q, c.E_star, c.R_star);
  std::printf("delta_1 = %.6g m  delta_2 = %.6g m  delta_T1 = %.6g m  delta_T2 = %.6g m\n",
              s.delta_1, s.delta_2, s.delta_T1, s.delta_T2);
  std::printf("N_T1 = %.6g N  N_T2 = %.6g N  b = %.6f  c = %.6f\n",
              rough::N_T1(s, c.E_star, c.R_star), rough::N_T2(s, c.E_star, c.R_star), s.b, s.c);
  if (!s.smooth)
    std::printf("k_N ~ N^p: p = %.4f (asperity), %.4f (transitional), 1/3 (hertzian)\n",
                1.0 - 1.0 / s.c, 1.0 - 1.0 / s.b);
}

int check_normal(const Options &o, const Contact &c) {
  const std::string &file = o.file;
  const double tol = o.tolerance >= 0 ? o.tolerance : 1e-12;
  const int stages_required = o.stages_required;
  const long show = o.show_every;
  const auto rows = table::read(file, 2, 2);
  double worst = 0.0, worst_delta = 0.0;
  int count[4] = {0, 0, 0, 0};
  // LIGGGHTS rebuilds delta as (sum of radii) - |x_j - x_i| from coordinates that the deck set from
  // a 15-significant-digit print, so delta carries an absolute error of up to ~D 5e-15; N inherits
  // it times its local exponent d ln N / d ln delta. The check allows that plus `tolerance` for
  // arithmetic.
  const double position_resolution = 1e-14 * c.D;
  int failures = 0;
  // Optional viscous part: -2 z sqrt(m_eff k_N) v_n with v_n = -v (approach), m_eff = m/2 (two
  // equal spheres) or m (wall), m = rho pi D^3 / 6.
  const double zeta = o.damping_ratio, v = o.approach_speed;
  const double mass = c.density * M_PI * c.D * c.D * c.D / 6.0;
  const double m_eff = o.partner == "wall" ? mass : 0.5 * mass;
  for (const auto &r : rows) {
    rough::NormalContact law = rough::normal_contact(c.stages, c.E_star, c.R_star, r[0]);
    // Sensitivity to delta: the elastic exponent bounds that of the damped force too (the viscous
    // part grows as sqrt(k_N), more slowly than N).
    const double exponent = law.N > 0 ? law.k_N * r[0] / law.N : 0.0;
    law.N += 2.0 * zeta * std::sqrt(m_eff * law.k_N) * v;
    ++count[static_cast<int>(law.stage)];
    const double err = std::fabs(r[1] - law.N) / std::fmax(law.N, 1e-300);
    if (err > tol + exponent * position_resolution / r[0]) ++failures;
    if (show > 0 && (&r - &rows.front()) % show == 0)
      std::printf(
          "  delta = %10.4e m  %-12s N_liggghts = %.10e N  N_law = %.10e N  rel. diff = %.1e\n",
          r[0], rough::stage_name(law.stage), r[1], law.N, err);
    if (err > worst) worst = err, worst_delta = r[0];
  }
  const int covered = (count[1] > 0) + (count[2] > 0) + (count[3] > 0);
  std::printf(
      "%s: %zu overlaps (asperity %d, transitional %d, hertzian %d); max |N_liggghts/N_law - 1| = "
      "%.3g at delta = %.4g m (tolerance %.3g + position resolution); %d outside\n",
      file.c_str(), rows.size(), count[1], count[2], count[3], worst, worst_delta, tol, failures);
  if (covered < stages_required) {
    std::fprintf(stderr, "check-normal: only %d of the %d required stages covered\n", covered,
                 stages_required);
    return 1;
  }
  return failures == 0 ? 0 : 1;
}

// Probe sphere sheared along x over a fixed sphere (or a wall). In the contact frame (normal e_n
// from the partner to the probe), the tangential force must be k_T s with k_T = Eq. 15 times the
// tangent k_N at the current overlap while it is below mu N, and mu N (sliding) after. The normal
// force must follow the law. Table columns: dx, dz of the probe relative to the partner, F_x, F_z
// on the probe.
int check_tangential(const Options &o, const Contact &c) {
  const std::string &file = o.file;
  const double mu = o.mu;
  const double tol = o.tolerance >= 0 ? o.tolerance : 1e-5;
  const bool wall = o.partner == "wall";
  const auto rows = table::read(file, 4, 3);
  const double ratio = rough::tangential_stiffness_ratio(c.nu);
  double worst_stick = 0.0, worst_slide = 0.0, worst_normal = 0.0, kt_over_kn = 0.0;
  int stick = 0, slide = 0;
  for (const auto &r : rows) {
    const double dx = r[0], dz = r[1], Fx = r[2], Fz = r[3];
    const double distance = wall ? dz : std::hypot(dx, dz);
    const double nx = wall ? 0.0 : dx / distance, nz = wall ? 1.0 : dz / distance;
    const double delta = (wall ? c.D / 2 : c.D) - distance;
    const double F_n = Fx * nx + Fz * nz;  // normal force on the probe
    const double F_t =
        std::fabs(Fx * nz - Fz * nx);  // tangential force magnitude (motion in the x-z plane)
    const rough::NormalContact law = rough::normal_contact(c.stages, c.E_star, c.R_star, delta);
    worst_normal = std::fmax(worst_normal, std::fabs(F_n / law.N - 1.0));
    const double k_T = ratio * law.k_N,
                 s = dx;  // s: tangential travel (rotation of e_n is < 1e-3 rad)
    if (k_T * s < 0.999 * mu * F_n && s > 0) {
      ++stick;
      worst_stick = std::fmax(worst_stick, std::fabs(F_t / (k_T * s) - 1.0));
      kt_over_kn = F_t / s / law.k_N;
    } else if (k_T * s > 1.001 * mu * F_n) {
      ++slide;
      worst_slide = std::fmax(worst_slide, std::fabs(F_t / (mu * F_n) - 1.0));
    }
  }
  std::printf(
      "%s: normal force max |F_n/N_law - 1| = %.3g; %d sticking rows, max |F_T/(k_T s) - 1| = "
      "%.3g, "
      "measured k_T/k_N = %.6f (Eq. 15: %.6f); %d sliding rows, max |F_T/(mu F_n) - 1| = %.3g "
      "(tolerance %.3g)\n",
      file.c_str(), worst_normal, stick, worst_stick, kt_over_kn, ratio, slide, worst_slide, tol);
  if (stick < 2 || slide < 2) {
    std::fprintf(stderr, "check-tangential: need at least 2 sticking and 2 sliding rows\n");
    return 1;
  }
  return (worst_stick <= tol && worst_slide <= tol && worst_normal <= tol) ? 0 : 1;
}

// decks/tests/contact_tangential_reload.liggghts: sheared at a constant overlap delta_0 by s, then
// pressed along the contact normal. While sheared both forms carry F_T = k_T(delta_0) s; pressed,
// the incremental form keeps it (no tangential motion, no increment) and the total form carries
// k_T(delta) s, k_T = Eq. 15 of the tangent k_N (docs/tangential_form.md). Table columns as
// check-tangential's. The two expectations must differ at the end by far more than the tolerance,
// so that the check tells the forms apart, and the contact must stick throughout.
int check_tangential_reload(const Options &o, const Contact &c) {
  const std::string &file = o.file;
  const double tol = o.tolerance >= 0 ? o.tolerance : 1e-5;
  const bool wall = o.partner == "wall", total = o.form == "total";
  const auto rows = table::read(file, 4, 4);
  const double ratio = rough::tangential_stiffness_ratio(c.nu);
  struct Row {
    double delta, s, F_n, F_t;
  };
  std::vector<Row> contact;
  for (const auto &r : rows) {
    const double dx = r[0], dz = r[1], Fx = r[2], Fz = r[3];
    const double distance = wall ? dz : std::hypot(dx, dz);
    const double nx = wall ? 0.0 : dx / distance, nz = wall ? 1.0 : dz / distance;
    contact.push_back({(wall ? c.D / 2 : c.D) - distance, dx, Fx * nx + Fz * nz,
                       std::fabs(Fx * nz - Fz * nx)});
  }
  const auto k_T = [&](double delta) {
    return ratio * rough::normal_contact(c.stages, c.E_star, c.R_star, delta).k_N;
  };
  // The shear rows are those at the first row's overlap (it changes by s^2/2D there, below 1e-6).
  const double delta_0 = contact.front().delta;
  std::size_t shear_rows = 0;
  while (shear_rows < contact.size() &&
         std::fabs(contact[shear_rows].delta / delta_0 - 1.0) < 1e-6)
    ++shear_rows;
  const std::size_t press_rows = contact.size() - shear_rows;
  if (shear_rows < 2 || press_rows < 2)
    throw std::runtime_error(file + ": need at least 2 rows of shear and 2 of pressing, found " +
                             std::to_string(shear_rows) + " and " + std::to_string(press_rows));
  const double s_end = contact[shear_rows - 1].s;
  double worst_shear = 0.0, worst_press = 0.0;
  int sliding = 0;
  for (std::size_t i = 0; i < contact.size(); ++i) {
    const Row &r = contact[i];
    const double expected = i < shear_rows ? k_T(r.delta) * r.s
                                           : (total ? k_T(r.delta) : k_T(delta_0)) * s_end;
    const double err = std::fabs(r.F_t / expected - 1.0);
    (i < shear_rows ? worst_shear : worst_press) =
        std::fmax(i < shear_rows ? worst_shear : worst_press, err);
    if (r.F_t >= o.mu * r.F_n) ++sliding;
  }
  const double delta_end = contact.back().delta;
  const double apart = k_T(delta_end) / k_T(delta_0) - 1.0;
  std::printf(
      "%s: %zu shear rows at delta = %.4g m, max |F_T/(k_T s) - 1| = %.3g; %zu pressing rows to "
      "delta = %.4g m, max |F_T/F_T,%s - 1| = %.3g (tolerance %.3g); k_T grew by %.3g, so the "
      "forms end %.3g apart; %d rows at mu N\n",
      file.c_str(), shear_rows, delta_0, worst_shear, press_rows, delta_end, o.form.c_str(),
      worst_press, tol, apart, apart, sliding);
  if (apart < 100 * tol) {
    std::fprintf(stderr,
                 "check-tangential-reload: k_T changed by only %.3g; press further (delta_end) so "
                 "that the forms differ by more than 100 tolerances\n",
                 apart);
    return 1;
  }
  if (sliding > 0) {
    std::fprintf(stderr,
                 "check-tangential-reload: %d rows slide at mu N; shear less so that the contact "
                 "sticks\n",
                 sliding);
    return 1;
  }
  return (worst_shear <= tol && worst_press <= tol) ? 0 : 1;
}

// The pre-stressed FCC sample as an include file for decks/prepare_fcc.liggghts.
int fcc_state(const Options &o, const Contact &c) {
  packing::FccInput in;
  in.D = c.D;
  in.E_star_pp = in.E_star_pw = c.E_star;  // walls are of the spheres' material (paper)
  in.pp = in.pw = c.stages;  // and roughness: S_q* = sqrt(2) S_q for both contact kinds
  in.sigma = o.sigma;
  in.layers_z = o.layers_z;
  in.layers_xy = o.layers_xy;
  const packing::FccState s = packing::fcc_prestress(in);
  const std::string &out = o.out;
  FILE *f = out.empty() ? stdout : std::fopen(out.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + out);
  std::fprintf(f,
               "# FCC sample pre-stressed to sigma' = %.6g Pa (rough-law fcc-state; "
               "docs/fcc_prestress.md)\n",
               in.sigma);
  std::fprintf(f, "# S_q = %.6g m per surface, %d x %d x %d spheres, %d fixed-point iterations\n",
               c.stages.S_q / std::sqrt(2.0), in.layers_xy, in.layers_xy, in.layers_z,
               s.iterations);
  std::fprintf(f, "variable fcc_d_x        equal %.17g   # in-layer centre distance, x rows [m]\n", s.d_x);
  std::fprintf(f, "variable fcc_d_y        equal %.17g   # in-layer centre distance, y rows [m]\n", s.d_y);
  std::fprintf(f, "variable fcc_h          equal %.17g   # layer spacing [m]\n", s.h);
  std::fprintf(
      f, "variable fcc_z_first    equal %.17g   # first layer centre above the bottom wall [m]\n",
      s.z_first);
  std::fprintf(f, "variable fcc_H          equal %.17g   # wall separation [m]\n", s.H);
  std::fprintf(f, "variable fcc_L_x        equal %.17g   # periodic box side in x [m]\n", s.L_x);
  std::fprintf(f, "variable fcc_L_y        equal %.17g   # periodic box side in y [m]\n", s.L_y);
  std::fprintf(f, "variable fcc_N_x        equal %.17g   # in-layer contact force, x rows [N]\n", s.N_x);
  std::fprintf(f, "variable fcc_N_y        equal %.17g   # in-layer contact force, y rows [N]\n", s.N_y);
  std::fprintf(f, "variable fcc_N_out      equal %.17g   # inter-layer contact force [N]\n",
               s.N_out);
  std::fprintf(f, "variable fcc_N_wall     equal %.17g   # wall contact force [N]\n", s.N_wall);
  std::fprintf(f, "variable fcc_delta_x    equal %.17g   # [m]\n", s.delta_x);
  std::fprintf(f, "variable fcc_delta_y    equal %.17g   # [m]\n", s.delta_y);
  std::fprintf(f, "variable fcc_delta_out  equal %.17g   # [m]\n", s.delta_out);
  std::fprintf(f, "variable fcc_delta_wall equal %.17g   # [m]\n", s.delta_wall);
  std::fprintf(
      f, "variable fcc_sigma_xx   equal %.17g   # Love-Weber sigma_xx of the construction [Pa]\n",
      packing::fcc_sigma_xx(in, s));
  if (f != stdout) std::fclose(f);
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "rough-law: the rough-surface force law (contact_models/rough_law.h) on the command line, "
      "and the checks of\n"
      "LIGGGHTS output against it. SI units; the material defaults to that of --study "
      "(studies/paper.toml).\n"
      "Exit status: 0 on success, 1 on a failed check, 2 on bad input."};
  app.name("rough-law");
  app.require_subcommand(1);
  Options o;
  const auto contact = [&](CLI::App *c) {
    c->add_option("--study", o.study, "study file whose material gives the defaults");
    c->add_option("--E", o.E,
                  "Young's modulus of both bodies [Pa] (default: 2 G_p (1 + nu_p) of the study)")
        ->check(CLI::Range(1.0, 1e15));
    c->add_option("--nu", o.nu, "Poisson's ratio of both bodies (default: the study's)")
        ->check(CLI::Range(-0.999, 0.4999));
    c->add_option("--D", o.D, "sphere diameter [m] (default: the study's)")
        ->check(CLI::Range(1e-12, 1e3));
    c->add_option("--density", o.density,
                  "particle density [kg/m^3] (check-normal with damping; default: the study's)")
        ->check(CLI::Range(1e-6, 1e6));
    c->add_option("--partner", o.partner, "sphere or wall (R = infinity)")
        ->check(CLI::IsMember({"sphere", "wall"}));
    c->add_option("--S_q", o.S_q, "RMS roughness of each surface [m]")
        ->required()
        ->check(CLI::Range(0.0, 1.0));
    c->add_option("--model", o.model, "rough or rough/cavarretta")
        ->check(CLI::IsMember({"rough", "rough/cavarretta"}));
    c->add_option("--k1", o.k1, "delta_1 = k1 S_q*")->check(CLI::Range(0.0, 1e3));
    c->add_option("--k2", o.k2, "delta_2 = k2 S_q*")->check(CLI::Range(0.0, 1e3));
    c->add_option("--cavarretta-delta-2", o.cavarretta_delta_2,
                  "delta_2 of rough/cavarretta (Eq. 8) [m]")
        ->check(CLI::Range(0.0, 1.0));
    return c;
  };
  CLI::App *stages = contact(app.add_subcommand(
      "stages", "the stage constants of one contact (thresholds, exponents b and c)"));
  CLI::App *table = contact(app.add_subcommand(
      "table", "delta, N, k_N and stage for overlaps from --delta-min to --delta-max"));
  table->add_option("--delta-min", o.delta_min, "[m]")->required()->check(CLI::Range(1e-15, 1.0));
  table->add_option("--delta-max", o.delta_max, "[m]")->required()->check(CLI::Range(1e-15, 1.0));
  table->add_option("--points", o.points, "overlaps, spread geometrically")
      ->check(CLI::Range(2, 10000000));
  CLI::App *normal = contact(app.add_subcommand(
      "check-normal",
      "compare a (delta [m], N [N]) table of decks/tests/contact_normal_sweep.liggghts"));
  normal->add_option("--file", o.file, "the table")->required();
  normal
      ->add_option("--tolerance", o.tolerance,
                   "relative (default 1e-12, plus the coordinate resolution)")
      ->check(CLI::Range(0.0, 1.0));
  normal
      ->add_option("--stages-required", o.stages_required,
                   "stages the table must cover (1 for S_q = 0)")
      ->check(CLI::Range(0, 3));
  normal->add_option("--show-every", o.show_every, "print every K-th row")
      ->check(CLI::Range(0L, 1000000000L));
  normal->add_option("--damping-ratio", o.damping_ratio, "expect N + 2 Z sqrt(m_eff k_N) V")
      ->check(CLI::Range(0.0, 1e3));
  normal->add_option("--approach-speed", o.approach_speed, "V [m/s]")->check(CLI::Range(0.0, 1e3));
  CLI::App *tangential = contact(app.add_subcommand(
      "check-tangential",
      "compare a (x, z, F_x, F_z) table of decks/tests/contact_tangential_shear.liggghts"));
  tangential->add_option("--file", o.file, "the table")->required();
  tangential->add_option("--mu", o.mu, "friction coefficient")
      ->required()
      ->check(CLI::Range(0.0, 10.0));
  tangential->add_option("--tolerance", o.tolerance, "relative (default 1e-5)")
      ->check(CLI::Range(0.0, 1.0));
  CLI::App *reload = contact(app.add_subcommand(
      "check-tangential-reload",
      "compare a (x, z, F_x, F_z) table of decks/tests/contact_tangential_reload.liggghts with "
      "the incremental or total tangential form"));
  reload->add_option("--file", o.file, "the table")->required();
  reload->add_option("--form", o.form, "incremental (tangential rough) or total (history)")
      ->required()
      ->check(CLI::IsMember({"incremental", "total"}));
  reload->add_option("--mu", o.mu, "friction coefficient of the deck")
      ->required()
      ->check(CLI::Range(0.0, 10.0));
  reload->add_option("--tolerance", o.tolerance, "relative (default 1e-5)")
      ->check(CLI::Range(0.0, 1.0));
  CLI::App *overlap = contact(app.add_subcommand(
      "overlap", "the overlap that carries --N newtons (the law's inverse) and k_N there"));
  overlap->add_option("--N", o.N, "normal force [N]")->required()->check(CLI::Range(0.0, 1e12));
  CLI::App *fcc = contact(app.add_subcommand(
      "fcc-state",
      "geometry of the pre-stressed FCC sample (docs/fcc_prestress.md) as LIGGGHTS variables"));
  fcc->add_option("--sigma", o.sigma, "isotropic stress [Pa]")
      ->required()
      ->check(CLI::Range(1e-3, 1e12));
  fcc->add_option("--layers-z", o.layers_z, "(001) layers")
      ->required()
      ->check(CLI::Range(2, 1000000));
  fcc->add_option("--layers-xy", o.layers_xy, "spheres per row")->check(CLI::Range(2, 10000));
  fcc->add_option("--out", o.out, "include file (default: stdout)");
  return tool::run(app, argc, argv, [&] {
    const Contact c = contact_from(o);
    if (*stages) return print_stages(c), 0;
    if (*table) {
      if (o.delta_max < o.delta_min)
        throw tool::UsageError("--delta-max must not be below --delta-min");
      std::printf("# delta[m] N[N] k_N[N/m] stage\n");
      for (int i = 0; i < o.points; ++i) {
        const double d =
            o.delta_min * std::pow(o.delta_max / o.delta_min, double(i) / (o.points - 1));
        const rough::NormalContact r = rough::normal_contact(c.stages, c.E_star, c.R_star, d);
        std::printf("%.15g %.15g %.15g %s\n", d, r.N, r.k_N, rough::stage_name(r.stage));
      }
      return 0;
    }
    if (*normal) return check_normal(o, c);
    if (*tangential) return check_tangential(o, c);
    if (*reload) return check_tangential_reload(o, c);
    if (*overlap) {
      const double delta = rough::overlap_at(c.stages, c.E_star, c.R_star, o.N);
      const rough::NormalContact k = rough::normal_contact(c.stages, c.E_star, c.R_star, delta);
      std::printf("%.10g %.10g %s\n", delta, k.k_N, rough::stage_name(k.stage));
      return 0;
    }
    return fcc_state(o, c);
  });
}
