// The study file (studies/*.toml, read with toml++): everything a study is made from, checked
// before anything runs. Every key is known (a typo is an error, never ignored), has a type and a
// range, and an error names the file, the line and the key. Keys and their meaning: README.md ("The
// study file") and studies/paper.toml, whose comments give the paper's source of every value.
#ifndef LIGGGHTS_ROUGH_STUDY_FILE_H
#define LIGGGHTS_ROUGH_STUDY_FILE_H

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "material.h"
#include "packing/fcc_prestress.h"
#include "packing/gradation.h"
#include "packing/stress_state.h"
#include "study/names.h"
#include "wave/plan.h"
#include "wave/reseat_step.h"

namespace study {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "auto" or a number, for the wave's time step and snapshot interval.
struct AutoOr {
  bool automatic = true;
  double value = 0.0;
  std::string text() const { return automatic ? "auto" : short_number(value); }
};

struct Study {
  std::string path;
  rough::Material material;          // S_q unset: one study row per value of `roughness`
  std::vector<double> roughness;     // particles.roughness [m]
  // particles.gradation: the grading curve and its size classes (empty: one diameter); the
  // material's D is then the classes' Sauter mean d32 (packing/gradation.h, docs/gradation.md)
  std::vector<packing::Sieve> gradation;
  std::vector<packing::SizeClass> size_classes;
  double gradation_accuracy = default_gradation_accuracy;
  static constexpr double default_gradation_accuracy = 2.0;  // percent passing
  bool graded() const { return !size_classes.empty(); }
  bool walls_like_particles = true;  // walls.roughness = "particles"
  double wall_roughness = 0.0;       // walls.roughness as a number [m]
  double mu_preparation = 0.0, mu_wave = 0.0;
  std::vector<std::string> packings;
  std::array<int, 3> fcc_layers{};  // spheres per row in x and y, (001) layers in z
  // samples.random_particles, samples.random_aspect (cloud length / width): one number for both
  // random packings, or a table of them ({ rdp = ..., rlp = ... }) naming each random packing
  // studied, so that each packing's sample is as large as its own V_S needs (docs/paper/fit.md:
  // the rough RLP needs a wider sample than RDP). Keyed "rdp", "rlp".
  std::map<std::string, long> random_particles;
  std::map<std::string, double> random_aspect;
  long random_seed = 0;
  std::vector<double> stresses;  // stress.mean [Pa], rising: the mean stress p' of each state
  // stress.ratios: sigma_x / sigma_z, sigma_y / sigma_z of every state above a random path's 1 kPa
  // start (isotropic: 1, 1; packing/stress_state.h)
  packing::StressRatios ratios;
  // wave.kind: "S" (along z, polarised in x: the transmitter moves in x), "S_y" (polarised in y)
  // or "P" (moves in z), or a list of them: every state gets a wave of each; the first is the
  // study's main wave (results, G0, the report's figures), the others named WAVE_<kind>.
  std::string wave_kind;
  std::vector<std::string> wave_kinds;
  double frequency = 0.0, double_amplitude = 0.0;  // frequency: the first of `frequencies`
  // wave.frequency: one number, or a sweep [f1, f2, ...] (rising): every state gets a wave at each;
  // the first is the study's main frequency (results, G0, the report's figures), the others are the
  // sweep (names: WAVE_f<f>; study-plan jobs --kind run lists them).
  std::vector<double> frequencies;
  std::string pulse = "cosine";
  int cycles = 3;
  AutoOr time_step, vtk_interval;
  // wave.figures: each wave's own PNGs (stresses, line, space-time, spectrum, wavefront); false
  // leaves them out (about 0.8 s of a wave's postprocessing), the records, V_S and the report's
  // figures unchanged. Not an input of a wave's simulation: a kept wave is not remade for it.
  bool figures = true;
  // wave.critical_fraction: the step of time_step = "auto" as a fraction of the state's critical
  // step, per packing (README, time step: the lattice needs a finer step than random packings).
  std::map<std::string, double> critical_fraction{{"fcc", 0.25}, {"rdp", 0.25}, {"rlp", 0.25}};
  // wave.speed_bound: the slowest a wave may travel, as a fraction of wave-plan's analytic V, per
  // packing; it sets the simulated time (wave/plan.h, which measured the defaults).
  std::map<std::string, double> speed_bound{{"fcc", wave::lattice_speed_bound},
                                            {"rdp", wave::random_speed_bound},
                                            {"rlp", wave::random_speed_bound}};
  // wave.reseat_time: the random states' damped re-seating on the wave deck's mesh walls before the
  // pulse [s] (100 damping times of 2e-5 s by default; the lattice's restart carries its meshes and
  // has none). At paper scale 1 ms moved V_S,P-P by at most 0.031 % up to 1 MPa and by +0.38 % at
  // 10 MPa (docs/paper/runs.md, fourteenth session).
  // One number, or per random packing ({ rdp = 2e-3, rlp = 4e-3 }).
  static constexpr double default_reseat_time = 2e-3;
  std::map<std::string, double> reseat_time{
      {"fcc", default_reseat_time}, {"rdp", default_reseat_time}, {"rlp", default_reseat_time}};
  // wave.reseat_damping_time: the re-seating's damping time constant tau [s] (wave/reseat_step.h),
  // one number or per random packing.
  // (an "fcc" entry is accepted and unused: the lattice is not re-seated)
  std::map<std::string, double> reseat_damping_time{{"fcc", wave::default_reseat_tau},
                                                    {"rdp", wave::default_reseat_tau},
                                                    {"rlp", wave::default_reseat_tau}};
  // wave.reseat_step: the re-seating's (and the relaxation's) step rule (wave/reseat_step.h):
  // "half_critical" by default, "wave" the wave's own step, "damping" the first rule.
  std::string reseat_step = "half_critical";
  // wave.reseat_relax_time and wave.reseat_relax_damping_time: a first stage of the re-seating, with
  // a milder damping that lets the slowest modes relax before the re-seating's own (wave/reseat_step.h);
  // none by default. One number each, or per random packing.
  std::map<std::string, double> reseat_relax_time{{"fcc", 0.0}, {"rdp", 0.0}, {"rlp", 0.0}};
  // wave.reseat_relax_transits: the relaxation's length in transits of the state's analytic V,
  // L / V_estimate (wave-plan), instead of in seconds: the slow modes' period is two transits
  // (docs/reseat_relaxation.md). One number or per random packing; not with reseat_relax_time.
  std::map<std::string, double> reseat_relax_transits{{"fcc", 0.0}, {"rdp", 0.0}, {"rlp", 0.0}};
  std::map<std::string, double> reseat_relax_damping_time{{"fcc", wave::default_relax_tau},
                                                          {"rdp", wave::default_relax_tau},
                                                          {"rlp", wave::default_relax_tau}};
  // samples.shared_start, per random packing: the path (its position in particles.roughness) whose
  // 1 kPa start other paths start from, and those paths (README, "Shared start"). true: the first
  // roughness', for all the others; false: none; a roughness: its start, for the roughnesses listed
  // after it (those before make their own: shared_start = 0.5e-6 with roughness [0, 0.5e-6, 1e-6]);
  // a list of roughnesses: the first one's start, for the others listed ([0.5e-6, 0, 1e-6]: the
  // 0.5 um law jams the cloud for all three). One value for both random packings, or a table naming
  // each one studied ({ rdp = true, rlp = [0.5e-6, 0, 1e-6] }).
  struct SharedStart {
    int maker = -1;            // -1: every path its own start
    std::vector<int> sharers;  // the paths that start from the maker's start
  };
  std::map<std::string, SharedStart> shared_start{{"rdp", {}}, {"rlp", {}}};
  const SharedStart &shared_start_of(const std::string &packing) const {
    static const SharedStart none;
    const auto it = shared_start.find(packing);
    return it != shared_start.end() && has_packing(packing) ? it->second : none;
  }
  bool shares_start(const std::string &packing) const {
    return shared_start_of(packing).maker >= 0;
  }
  // the roughness (its position in particles.roughness) whose start the path of roughness position
  // k starts from, or -1: the path makes its own
  int start_roughness_of(const std::string &packing, std::size_t k) const {
    const SharedStart &shared = shared_start_of(packing);
    for (int j : shared.sharers)
      if (j == static_cast<int>(k)) return shared.maker;
    return -1;
  }
  bool any_shared_start() const { return shares_start("rdp") || shares_start("rlp"); }
  // samples.preparation_step: the random preparation's time step as a fraction of sqrt(m / k_N) at
  // ten times the stage's contact force (0.15 until issue 13; the servo's relaxation per update keeps
  // its physical length, so its steps scale by 0.15 / fraction).
  double preparation_step = default_preparation_step;
  static constexpr double default_preparation_step = 0.15;
  // samples.compression_step: the same fraction for the stages that compress a saved static state to
  // each sigma' of the study (default: preparation_step). The start (cloud, frictionless stage, 1 kPa)
  // keeps preparation_step: the loose phase's jamming overshoots to ten times its target and more,
  // where rough contacts are as stiff as Hertz's although their step was sized by the softer rough
  // stiffness at 10 sigma' D^2 (at 0.2 a 2,000-sphere RDP S_q = 0.5 um cloud blew up at the end of its
  // loose phase; docs/paper/runs.md, fifteenth session).
  double compression_step = default_preparation_step;
  // samples.frictionless_end: when RDP's frictionless stage ends. "held" (the default, every state
  // made before issue 13's change): the servo holds 1 kPa within 3 % with a net contact force below
  // 5 % of the mean. "reached" (the paper: "once sigma' reached 1 kPa, mu was increased to 0.15"):
  // at the first servo update where the jammed packing, no longer in flight and with that net force,
  // has a mean stress within 3 % of 1 kPa. A barely jammed frictionless packing creeps and its
  // stress falls and rises for a hundred updates before it is held (docs/paper/fit.md); the
  // mu = 0.15 stage that follows makes the 1 kPa state static either way. "at_least" (the paper's
  // words read as a threshold): at the first such update whose mean stress is at least 1 kPa less the
  // 3 %; the creeping packing's stress relaxes by half within two or three updates of each rise, so
  // that a rise rarely ends within 3 % of 1 kPa.
  std::string frictionless_end = "held";
  // samples.undamped_check_steps: the undamped steps after each random stage's saving that must keep
  // its stresses (at preparation_step 0.15; scaled like the servo's relaxation to keep its physical
  // length). The state is saved before them, so they check it and do not make it: 0 leaves the check
  // out (the saved state is then judged by packing-state's equilibrium limits alone) and makes the
  // same states (docs/paper/fit.md, twenty-ninth session).
  long undamped_check_steps = default_undamped_check_steps;
  static constexpr long default_undamped_check_steps = 2000;
  // samples.shared_start_remade: whether a path that starts from another path's 1 kPa start
  // (shared_start) first makes the 1 kPa state again with its own law (true, the default, every
  // state made before the key existed: the stage, 17-35 s at the paper-fit size, holds 1 kPa until
  // the new law's contacts are in equilibrium) or compresses from the shared state straight to the
  // first stress (false; its servo starts there from the affine gain like any later stage).
  bool shared_start_remade = true;

  bool has_packing(const std::string &p) const {
    for (const auto &q : packings)
      if (q == p) return true;
    return false;
  }
  bool has_random() const { return has_packing("rdp") || has_packing("rlp"); }
  std::string direction() const { return direction_of(wave_kind); }
  static std::string direction_of(const std::string &kind) {
    return kind == "S" ? "x" : kind == "S_y" ? "y" : "z";
  }
  // The material of one study row: particles of roughness S_q, walls as the study says.
  rough::Material material_for(double S_q) const {
    rough::Material m = material;
    m.S_q = S_q;
    m.S_q_wall = walls_like_particles ? S_q : wall_roughness;
    m.check();
    return m;
  }
};

// Seeds LIGGGHTS' random insertion accepts: primes above 10000, and none the cloud deck already
// uses (decks/include/random_cloud.liggghts: sphere template and size distribution).
constexpr long deck_seeds[] = {32452843, 49979687};
inline bool is_prime(long n) {
  if (n < 2) return false;
  for (long p = 2; p * p <= n; ++p)
    if (n % p == 0) return false;
  return true;
}

namespace detail {

inline std::string where(const std::string &file, const toml::node &n) {
  return file + ":" + std::to_string(n.source().begin.line);
}

// Every key a study file may hold (README, "The study file"); anything else is refused before any
// value is read, so that a typo is reported as what it is.
inline const std::map<std::string, std::set<std::string>> &schema() {
  static const std::map<std::string, std::set<std::string>> keys = {
      {"material", {"shear_modulus", "poisson_ratio", "density"}},
      {"particles",
       {"diameter", "gradation", "gradation_accuracy", "roughness", "roughness_cv",
        "roughness_accuracy"}},
      {"walls", {"roughness"}},
      {"law",
       {"model", "delta_1_coefficient", "delta_2_coefficient", "cavarretta_delta_2",
        "cavarretta_shape_length", "surface_hardness", "tangential_form"}},
      {"friction", {"preparation", "wave"}},
      {"samples",
       {"packings", "fcc_layers", "random_particles", "random_aspect", "random_seed",
        "shared_start", "preparation_step", "compression_step", "frictionless_end",
        "shared_start_remade", "undamped_check_steps"}},
      {"stress", {"mean", "ratios"}},
      {"wave",
       {"kind", "frequency", "double_amplitude", "pulse", "cycles", "time_step", "vtk_interval",
        "figures", "critical_fraction", "speed_bound", "reseat_time", "reseat_damping_time",
        "reseat_relax_time", "reseat_relax_damping_time", "reseat_relax_transits", "reseat_step"}},
  };
  return keys;
}

class Reader {
 public:
  Reader(const std::string &file, const toml::table &root) : file_(file), root_(root) {}

  const toml::node *find(const std::string &key) {
    const std::size_t dot = key.find('.');
    const toml::table *section = root_[key.substr(0, dot)].as_table();
    if (!section) return nullptr;
    return section->get(key.substr(dot + 1));
  }
  // The error of one key: the file and the line of the value (of its table when the key is
  // missing).
  [[noreturn]] void fail(const toml::node *n, const std::string &key,
                         const std::string &what) const {
    const toml::node *table = root_.get(key.substr(0, key.find('.')));
    throw Error((n       ? where(file_, *n)
                 : table ? where(file_, *table)
                         : file_) +
                ": key '" + key + "': " + what);
  }
  const toml::node &require(const std::string &key, const char *type) {
    const toml::node *n = find(key);
    if (!n) fail(nullptr, key, std::string("missing (") + type + ")");
    return *n;
  }
  double as_number(const toml::node &n, const std::string &key) const {
    if (const auto v = n.value_exact<double>()) return *v;
    if (const auto v = n.value_exact<int64_t>()) return static_cast<double>(*v);
    fail(&n, key, "must be a number, got " + type_name(n));
  }
  double number(const std::string &key, double lo, double hi, const std::string &range) {
    const toml::node &n = require(key, "a number");
    return in_range(n, key, as_number(n, key), lo, hi, range);
  }
  double number_or(const std::string &key, double fallback, double lo, double hi,
                   const std::string &range) {
    const toml::node *n = find(key);
    return n ? in_range(*n, key, as_number(*n, key), lo, hi, range) : fallback;
  }
  double in_range(const toml::node &n, const std::string &key, double v, double lo, double hi,
                  const std::string &range) const {
    if (!std::isfinite(v) || v < lo || v > hi) fail(&n, key, readable(v) + " is outside " + range);
    return v;
  }
  long integer(const std::string &key, long lo, long hi, bool required, long fallback) {
    const toml::node *n = required ? &require(key, "an integer") : find(key);
    return n ? integer_of(*n, key, lo, hi) : fallback;
  }
  long integer_of(const toml::node &n, const std::string &key, long lo, long hi) const {
    const auto v = n.value_exact<int64_t>();
    if (!v) fail(&n, key, "must be an integer, got " + type_name(n));
    if (*v < lo || *v > hi)
      fail(&n, key,
           std::to_string(*v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
               "]");
    return static_cast<long>(*v);
  }
  std::string text(const std::string &key, const std::set<std::string> &allowed, bool required,
                   const std::string &fallback) {
    const toml::node *n = required ? &require(key, "a string") : find(key);
    if (!n) return fallback;
    const auto v = n->value_exact<std::string>();
    if (!v) fail(n, key, "must be a string, got " + type_name(*n));
    if (!allowed.count(*v)) fail(n, key, "'" + *v + "' is not one of " + list(allowed));
    return *v;
  }
  bool boolean(const std::string &key, bool fallback) {
    const toml::node *n = find(key);
    if (!n) return fallback;
    const auto v = n->value_exact<bool>();
    if (!v) fail(n, key, "must be true or false, got " + type_name(*n));
    return *v;
  }
  std::vector<const toml::node *> array(const std::string &key) {
    const toml::node &n = require(key, "an array, e.g. [1, 2]");
    const toml::array *a = n.as_array();
    if (!a) fail(&n, key, "must be an array, got " + type_name(n));
    if (a->empty()) fail(&n, key, "must not be empty");
    std::vector<const toml::node *> out;
    for (const auto &e : *a) out.push_back(&e);
    return out;
  }
  AutoOr auto_or(const std::string &key, double lo, double hi, const std::string &range,
                 bool required) {
    AutoOr out;
    const toml::node *n = required ? &require(key, "\"auto\" or a number") : find(key);
    if (!n) return out;
    if (const auto s = n->value_exact<std::string>()) {
      if (*s != "auto") fail(n, key, "'" + *s + "' is neither \"auto\" nor a number");
      return out;
    }
    out.automatic = false;
    out.value = in_range(*n, key, as_number(*n, key), lo, hi, range);
    return out;
  }
  void refuse_unknown() const {
    for (const auto &[section, node] : root_) {
      const std::string s(section.str());
      const toml::table *t = node.as_table();
      const auto known = schema().find(s);
      if (known == schema().end()) {
        std::string tables;
        for (const auto &k : schema())
          tables += (tables.empty() ? "" : ", ") + ("[" + k.first + "]");
        throw Error(where(file_, node) + ": unknown " +
                    (t ? "table [" + s + "]" : "key '" + s + "' outside any table") +
                    " (tables: " + tables + ")");
      }
      if (!t) throw Error(where(file_, node) + ": '" + s + "' must be a table ([" + s + "])");
      for (const auto &[key, value] : *t) {
        if (!known->second.count(std::string(key.str())))
          throw Error(where(file_, value) + ": unknown key '" + s + "." + std::string(key.str()) +
                      "' (keys of [" + s + "]: " + list(known->second) + ")");
      }
    }
  }
  static std::string type_name(const toml::node &n) {
    switch (n.type()) {
      case toml::node_type::string:
        return "a string";
      case toml::node_type::integer:
        return "an integer";
      case toml::node_type::floating_point:
        return "a number";
      case toml::node_type::boolean:
        return "a boolean";
      case toml::node_type::array:
        return "an array";
      case toml::node_type::table:
        return "a table";
      default:
        return "a date or time";
    }
  }
  static std::string list(const std::set<std::string> &s) {
    std::string out;
    for (const auto &x : s) out += (out.empty() ? "" : ", ") + ("'" + x + "'");
    return out;
  }

 private:
  std::string file_;
  const toml::table &root_;
};

}  // namespace detail

inline toml::table parse_toml(const std::string &path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error &e) {
    const auto line = e.source().begin.line;
    throw Error(path + ":" + std::to_string(line) +
                ": not valid TOML: " + std::string(e.description()));
  }
}

inline Study read_study(const std::string &path) {
  const toml::table root = parse_toml(path);
  detail::Reader r(path, root);
  r.refuse_unknown();
  Study s;
  s.path = path;
  rough::Material &m = s.material;
  m.G_p = r.number("material.shear_modulus", 1e-300, 1e15, "(0, 1e15] Pa");
  if (m.G_p <= 0)
    r.fail(r.find("material.shear_modulus"), "material.shear_modulus", "must be > 0 Pa");
  const toml::node &nu = r.require("material.poisson_ratio", "a number");
  m.nu_p = r.as_number(nu, "material.poisson_ratio");
  if (!(m.nu_p > -1 && m.nu_p < 0.5))
    r.fail(&nu, "material.poisson_ratio", readable(m.nu_p) + " is outside (-1, 0.5)");
  m.rho_p = r.number("material.density", 1e-300, 1e6, "(0, 1e6] kg/m^3");
  // One diameter, or a grading curve [[d, percent passing by mass], ...] (random packings): D is then
  // the classes' Sauter mean d32, the diameter of the mean contact force.
  if (const toml::node *g = r.find("particles.gradation")) {
    if (const toml::node *d = r.find("particles.diameter"))
      r.fail(d, "particles.diameter",
             "give either particles.diameter or particles.gradation, not both (with a gradation D is "
             "its Sauter mean d32)");
    for (const toml::node *row : r.array("particles.gradation")) {
      const toml::array *pair = row->as_array();
      if (!pair || pair->size() != 2)
        r.fail(row, "particles.gradation",
               "each entry must be [sieve size in m, percent passing by mass]");
      const double d = r.as_number(*pair->get(0), "particles.gradation"),
                   passing = r.as_number(*pair->get(1), "particles.gradation");
      if (!(d > 0 && d <= 1e3))
        r.fail(row, "particles.gradation", readable(d) + " m is not a sieve size in (0, 1e3] m");
      s.gradation.push_back({d, passing});
    }
    s.gradation_accuracy = r.number_or("particles.gradation_accuracy",
                                       Study::default_gradation_accuracy, 0.1, 20,
                                       "[0.1, 20] percent passing");
    try {
      s.size_classes = packing::size_classes(s.gradation, s.gradation_accuracy);
    } catch (const std::invalid_argument &e) {
      r.fail(g, "particles.gradation", e.what());
    }
    if (s.size_classes.size() > 200)
      r.fail(r.find("particles.gradation_accuracy"), "particles.gradation_accuracy",
             std::to_string(s.size_classes.size()) + " size classes: more than 200; raise it");
    m.D = packing::sauter_mean(s.size_classes);
  } else {
    m.D = r.number("particles.diameter", 1e-300, 1e3, "(0, 1e3] m");
    if (const toml::node *a = r.find("particles.gradation_accuracy"))
      r.fail(a, "particles.gradation_accuracy", "is read only with particles.gradation; remove it");
  }
  // The law: the paper's (offsets delta_1, delta_2 = coefficient x S_q*) or its reduction to
  // Cavarretta et al.'s (below Eq. 14), whose delta_2 is given, or follows from Eq. 8 with the shape
  // length r and the surface hardness H. Keys of the other law are refused, not ignored.
  m.cavarretta = r.text("law.model", {"rough", "rough/cavarretta"}, false, "rough") ==
                 "rough/cavarretta";
  const char *paper_keys[] = {"law.delta_1_coefficient", "law.delta_2_coefficient"};
  const char *cavarretta_keys[] = {"law.cavarretta_delta_2", "law.cavarretta_shape_length",
                                   "law.surface_hardness"};
  if (m.cavarretta) {
    for (const char *k : paper_keys)
      if (const toml::node *n = r.find(k))
        r.fail(n, k,
               "is not used by law.model = \"rough/cavarretta\" (delta_1 = 0; delta_2 is "
               "law.cavarretta_delta_2 or Eq. 8); remove it");
    const toml::node *given = r.find("law.cavarretta_delta_2");
    const toml::node *r_node = r.find("law.cavarretta_shape_length");
    const toml::node *H_node = r.find("law.surface_hardness");
    if (given && (r_node || H_node))
      r.fail(r_node ? r_node : H_node, r_node ? "law.cavarretta_shape_length" : "law.surface_hardness",
             "give either law.cavarretta_delta_2 or the two parameters of Eq. 8, not both");
    if (given) {
      m.cavarretta_delta_2 =
          r.number("law.cavarretta_delta_2", 0, 0.1 * m.D, "[0, D/10] m (delta_2 of Eq. 7)");
    } else {
      if (!r_node || !H_node)
        r.fail(r_node ? r_node : H_node, r_node ? "law.surface_hardness" : "law.cavarretta_shape_length",
               "missing: law.model = \"rough/cavarretta\" needs law.cavarretta_delta_2 [m], or "
               "law.cavarretta_shape_length r [m] and law.surface_hardness H [Pa] (Eq. 8)");
      const double shape = r.number("law.cavarretta_shape_length", 1e-300, 1e3, "(0, 1e3] m");
      const double H = r.number("law.surface_hardness", 1e-300, 1e15, "(0, 1e15] Pa");
      m.cavarretta_delta_2 = rough::cavarretta_delta_2(shape, H, m.E_star());  // Eq. 8
      if (!(m.cavarretta_delta_2 <= 0.1 * m.D))
        r.fail(H_node, "law.surface_hardness",
               "Eq. 8 gives delta_2 = " + readable(m.cavarretta_delta_2) +
                   " m, above D/10: r or H is not a surface's");
    }
  } else {
    for (const char *k : cavarretta_keys)
      if (const toml::node *n = r.find(k))
        r.fail(n, k, "is read only with law.model = \"rough/cavarretta\"; remove it");
    m.delta_1_coefficient = r.number_or(
        "law.delta_1_coefficient", rough::default_delta_1_coefficient, 0, 1e3, "[0, 1e3]");
    m.delta_2_coefficient = r.number_or(
        "law.delta_2_coefficient", rough::default_delta_2_coefficient, 0, 1e3, "[0, 1e3]");
  }
  m.tangential_total = r.text("law.tangential_form", {"incremental", "total"}, false,
                              "incremental") == "total";
  const std::string S_q_range = "[0, D/10] m (an RMS roughness of the sphere's surface)";
  for (const toml::node *n : r.array("particles.roughness")) {
    const double v = r.in_range(*n, "particles.roughness", r.as_number(*n, "particles.roughness"),
                                0, 0.1 * m.D, S_q_range);
    for (double w : s.roughness)
      if (w == v) r.fail(n, "particles.roughness", readable(v) + " m is listed twice");
    s.roughness.push_back(v);
  }
  // A log-normal spread of S_q over the spheres (mean: each particles.roughness), as atom types.
  m.roughness_cv = r.number_or("particles.roughness_cv", 0.0, 0, 3, "[0, 3]");
  const toml::node *accuracy = r.find("particles.roughness_accuracy");
  m.roughness_accuracy = r.number_or("particles.roughness_accuracy",
                                     rough::Material::default_roughness_accuracy, 1e-3, 0.2,
                                     "[0.001, 0.2]");
  for (double mean : s.roughness) {
    rough::RoughnessTypes types;
    try {
      types = rough::lognormal_types(mean, m.roughness_cv, m.roughness_accuracy);
    } catch (const std::invalid_argument &e) {
      r.fail(accuracy ? accuracy : r.find("particles.roughness_cv"),
             accuracy ? "particles.roughness_accuracy" : "particles.roughness_cv",
             std::string(e.what()) + " (S_q = " + readable(mean) + " m)");
    }
    if (types.S_q.back() > 0.1 * m.D)
      r.fail(r.find("particles.roughness_cv"), "particles.roughness_cv",
             "the roughest type of S_q = " + readable(mean) + " m is " +
                 readable(types.S_q.back()) + " m, above D/10");
  }
  {
    const toml::node &w = r.require("walls.roughness", "\"particles\" or a number in m");
    if (const auto t = w.value_exact<std::string>()) {
      if (*t != "particles")
        r.fail(&w, "walls.roughness", "'" + *t + "' is neither \"particles\" nor a number in m");
    } else {
      s.walls_like_particles = false;
      s.wall_roughness = r.in_range(w, "walls.roughness", r.as_number(w, "walls.roughness"), 0,
                                    0.1 * m.D, S_q_range);
    }
  }
  s.mu_preparation = r.number("friction.preparation", 0, 10, "[0, 10]");
  s.mu_wave = r.number("friction.wave", 0, 10, "[0, 10]");

  for (const toml::node *n : r.array("samples.packings")) {
    const auto v = n->value_exact<std::string>();
    if (!v || (*v != "fcc" && *v != "rdp" && *v != "rlp"))
      r.fail(n, "samples.packings", "each entry must be \"fcc\", \"rdp\" or \"rlp\"");
    if (s.has_packing(*v)) r.fail(n, "samples.packings", "'" + *v + "' is listed twice");
    s.packings.push_back(*v);
  }
  if (s.has_packing("fcc")) {
    const auto layers = r.array("samples.fcc_layers");
    if (layers.size() != 3)
      r.fail(layers[0], "samples.fcc_layers", "must be [spheres in x, spheres in y, layers in z]");
    for (int i = 0; i < 3; ++i) {
      const auto v = layers[i]->value_exact<int64_t>();
      if (!v || *v < 2 || *v > 100000)
        r.fail(layers[i], "samples.fcc_layers", "each entry must be an integer in [2, 100000]");
      s.fcc_layers[i] = static_cast<int>(*v);
    }
    if (s.fcc_layers[0] != s.fcc_layers[1])
      r.fail(layers[0], "samples.fcc_layers",
             "the lattice is square in x and y: the first two entries must be equal");
  }
  // A value for both random packings, or a table naming (at least) each random packing studied;
  // read(node, packing) reads one value (packing: the table's entry, empty for the single value).
  // An optional key that is absent leaves `out` as it is.
  const auto per_random_packing = [&](const std::string &key, const char *type, bool required,
                                      const auto &read, auto &out) {
    const toml::node *n = required ? &r.require(key, type) : r.find(key);
    if (!n) return;
    const toml::table *t = n->as_table();
    if (!t) {
      out["rdp"] = out["rlp"] = read(*n, std::string());
      return;
    }
    for (const auto &[name, value] : *t) {
      const std::string p(name.str());
      if (p != "rdp" && p != "rlp")
        r.fail(&value, key, "'" + p + "' is not a random packing (\"rdp\" or \"rlp\")");
      out[p] = read(value, p);
    }
    for (const auto &p : s.packings)
      if (p != "fcc" && !t->contains(p))
        r.fail(n, key, "the table has no entry for the packing '" + p + "'");
  };
  if (s.has_random()) {
    per_random_packing(
        "samples.random_particles", "an integer or a table of them", true,
        [&](const toml::node &v, const std::string &) {
          return r.integer_of(v, "samples.random_particles", 10, 100000000);
        },
        s.random_particles);
    per_random_packing(
        "samples.random_aspect", "a number or a table of them", true,
        [&](const toml::node &v, const std::string &) {
          return r.in_range(v, "samples.random_aspect", r.as_number(v, "samples.random_aspect"),
                            0.5, 100, "[0.5, 100] (cloud length / width)");
        },
        s.random_aspect);
    s.random_seed = r.integer("samples.random_seed", 10001, 2147483647, false, 15485863);
    const toml::node *seed = r.find("samples.random_seed");
    if (!is_prime(s.random_seed))
      r.fail(
          seed, "samples.random_seed",
          std::to_string(s.random_seed) + " is not a prime (LIGGGHTS needs a prime above 10000)");
    for (long t : deck_seeds)
      if (s.random_seed == t)
        r.fail(seed, "samples.random_seed",
               std::to_string(t) + " is used by decks/include/random_cloud.liggghts; choose another prime");
  }

  // A stress must leave the contacts in the small-strain range of the law: sigma' below G_p / 100.
  const std::string stress_range = "(0, G_p/100] Pa";
  double previous = s.has_random() ? 1e3 : 0.0;  // a random path starts at 1 kPa (paper) and rises
  for (const toml::node *n : r.array("stress.mean")) {
    const double v = r.as_number(*n, "stress.mean");
    if (!(v > 0) || !(v <= 0.01 * m.G_p))
      r.fail(n, "stress.mean", readable(v) + " Pa is outside " + stress_range);
    if (!(v > previous))
      r.fail(n, "stress.mean",
             "stresses must rise" +
                 std::string(s.has_random() ? " from the random path's 1e3 Pa" : "") + ", got " +
                 readable(v) + " after " + readable(previous));
    s.stresses.push_back(v);
    previous = v;
  }
  // An anisotropic state: sigma_x / sigma_z and sigma_y / sigma_z, within [0.2, 5] (K0 of soils is
  // 0.3-1; a passive state up to about 3-5).
  if (const toml::node *n = r.find("stress.ratios")) {
    const auto ratios = r.array("stress.ratios");
    if (ratios.size() != 2)
      r.fail(n, "stress.ratios", "must be [sigma_x / sigma_z, sigma_y / sigma_z], two numbers");
    s.ratios.x = r.in_range(*ratios[0], "stress.ratios", r.as_number(*ratios[0], "stress.ratios"),
                            0.2, 5, "[0.2, 5]");
    s.ratios.y = r.in_range(*ratios[1], "stress.ratios", r.as_number(*ratios[1], "stress.ratios"),
                            0.2, 5, "[0.2, 5]");
    for (double mean : s.stresses) {
      const auto principal = packing::principal_stresses(mean, s.ratios);
      for (int i = 0; i < 3; ++i)
        if (!(principal[i] <= 0.01 * m.G_p))
          r.fail(n, "stress.ratios",
                 std::string("sigma_") + "xyz"[i] + " = " + readable(principal[i]) +
                     " Pa of the mean " + readable(mean) + " Pa is above G_p/100");
    }
  }

  {
    const std::set<std::string> kinds = {"S", "S_y", "P"};
    const toml::node &kn = r.require("wave.kind", "\"S\", \"S_y\" or \"P\", or a list of them");
    std::vector<const toml::node *> values{&kn};
    if (kn.is_array()) values = r.array("wave.kind");
    for (const toml::node *n : values) {
      const auto v = n->value_exact<std::string>();
      if (!v) r.fail(n, "wave.kind", "must be a string ('S', 'S_y' or 'P'), got " + r.type_name(*n));
      if (!kinds.count(*v)) r.fail(n, "wave.kind", "'" + *v + "' is not one of " + r.list(kinds));
      for (const auto &k : s.wave_kinds)
        if (k == *v) r.fail(n, "wave.kind", "'" + *v + "' is listed twice");
      s.wave_kinds.push_back(*v);
    }
    s.wave_kind = s.wave_kinds.front();
  }
  {
    const toml::node &fn = r.require("wave.frequency", "a number in Hz, or a rising list of them");
    std::vector<const toml::node *> values{&fn};
    if (fn.is_array()) values = r.array("wave.frequency");
    for (const toml::node *n : values) {
      const double v = r.in_range(*n, "wave.frequency", r.as_number(*n, "wave.frequency"), 1, 1e9,
                                  "[1, 1e9] Hz");
      if (!s.frequencies.empty() && !(v > s.frequencies.back()))
        r.fail(n, "wave.frequency",
               "the frequencies of a sweep must rise, got " + readable(v) + " after " +
                   readable(s.frequencies.back()));
      s.frequencies.push_back(v);
    }
    s.frequency = s.frequencies.front();
  }
  s.double_amplitude = r.number("wave.double_amplitude", 1e-15, 1e-3, "[1e-15, 1e-3] m");
  if (s.double_amplitude > 1e-3 * m.D)
    r.fail(r.find("wave.double_amplitude"), "wave.double_amplitude",
           "above D/1000: not a small-strain wave");
  s.pulse = r.text("wave.pulse", {"cosine", "hann"}, false, "cosine");
  s.reseat_step = r.text("wave.reseat_step", wave::reseat_rules(), false, "half_critical");
  s.cycles = static_cast<int>(r.integer("wave.cycles", 1, 100, false, 3));
  s.time_step = r.auto_or("wave.time_step", 1e-14, 1e-3, "[1e-14, 1e-3] s", true);
  // 20 steps per period of the pulse at least (velocity Verlet resolves a sine to 1 % with 20
  // steps).
  if (!s.time_step.automatic && 1.0 / (s.frequencies.back() * s.time_step.value) < 20)
    r.fail(r.find("wave.time_step"), "wave.time_step",
           readable(s.time_step.value) +
               " s resolves the period 1/f = " + readable(1.0 / s.frequencies.back()) +
               " s with fewer than 20 steps: lower wave.time_step or wave.frequency");
  s.vtk_interval = r.auto_or("wave.vtk_interval", 0, 1, "[0, 1] s (0: no snapshots)", false);
  s.figures = r.boolean("wave.figures", true);
  // A number for every packing, or a table of packings (an absent key keeps the defaults).
  const auto per_packing = [&](const std::string &key, double lo, double hi,
                               const std::string &range, std::map<std::string, double> &out) {
    const toml::node *n = r.find(key);
    if (!n) return;
    if (const toml::table *t = n->as_table()) {
      for (const auto &[name, value] : *t) {
        const std::string p(name.str());
        if (!out.count(p))
          r.fail(&value, key, "'" + p + "' is not a packing (\"fcc\", \"rdp\" or \"rlp\")");
        out[p] = r.in_range(value, key, r.as_number(value, key), lo, hi, range);
      }
    } else {
      const double v = r.in_range(*n, key, r.as_number(*n, key), lo, hi, range);
      for (auto &entry : out) entry.second = v;
    }
  };
  // Below 1 (velocity Verlet is unstable at the critical step), at most 0.9 (the critical step is
  // that of the stiffest contact, estimated).
  per_packing("wave.critical_fraction", 0.01, 0.9, "[0.01, 0.9] (of the critical step)",
              s.critical_fraction);
  // At least 0.1: a tenth of the analytic V would simulate ten transits; at most 1 (the lattice's
  // dispersion slows it; a random packing is slower than the homogeneous model, wave/plan.h).
  per_packing("wave.speed_bound", 0.1, 1.0, "[0.1, 1] (of the analytic V)", s.speed_bound);
  // The random states' re-seating (the lattice's restart carries its meshes and has none).
  per_packing("wave.reseat_time", 1e-4, 1e-2,
              "[1e-4, 1e-2] s (damped re-seating of a random state before the pulse)", s.reseat_time);
  per_packing("wave.reseat_damping_time", 1e-6, 1e-3,
              "[1e-6, 1e-3] s (damping time constant of the re-seating)", s.reseat_damping_time);
  // At most a tenth of the re-seating: a damping that has not acted ten times leaves the walls' start.
  if (const toml::node *n = r.find("wave.reseat_damping_time"))
    for (const auto &[p, tau] : s.reseat_damping_time)
      if (!wave::reseat_settles(tau, s.reseat_time.at(p)))
        r.fail(n, "wave.reseat_damping_time",
               readable(tau) + " s is more than a tenth of wave.reseat_time (" +
                   readable(s.reseat_time.at(p)) + " s" + (n->is_table() ? " for " + p : "") +
                   "): the damping would not act long enough to settle the sample");
  per_packing("wave.reseat_relax_time", 0, 1e-2,
              "[0, 1e-2] s (the slow modes' relaxation before the re-seating; 0: none)",
              s.reseat_relax_time);
  per_packing("wave.reseat_relax_transits", 0, 20,
              "[0, 20] (the relaxation's length in transits L / V of the state's analytic V; 0: none)",
              s.reseat_relax_transits);
  if (const toml::node *n = r.find("wave.reseat_relax_transits"))
    for (const auto &[p, transits] : s.reseat_relax_transits)
      if (transits > 0 && s.reseat_relax_time.at(p) > 0)
        r.fail(n, "wave.reseat_relax_transits",
               "the relaxation is given in seconds too (wave.reseat_relax_time" +
                   (n->is_table() ? " for " + p : std::string()) + "): give one of the two");
  per_packing("wave.reseat_relax_damping_time", 1e-6, 1e-3,
              "[1e-6, 1e-3] s (damping time constant of the slow modes' relaxation)",
              s.reseat_relax_damping_time);
  // The same ten damping times for the relaxation given in seconds (named at its damping time when
  // that is given, else at its time; given in transits, wave-plan checks it against the state's V).
  const char *relax_key = r.find("wave.reseat_relax_damping_time") ? "wave.reseat_relax_damping_time"
                                                                   : "wave.reseat_relax_time";
  if (const toml::node *n = r.find(relax_key))
    for (const auto &[p, tau] : s.reseat_relax_damping_time) {
      const double time = s.reseat_relax_time.at(p);
      if (time > 0 && !wave::reseat_settles(tau, time))
        r.fail(n, relax_key,
               "the relaxation's damping time " + readable(tau) +
                   " s is more than a tenth of its time (" + readable(time) + " s" +
                   (n->is_table() ? " for " + p : "") +
                   "): the damping would not act long enough to relax the sample");
    }
  per_random_packing(
      "samples.shared_start", "true, false, a roughness or a list of them, or a table of them",
      false,
      [&](const toml::node &v, const std::string &p) -> Study::SharedStart {
        const std::string key = p.empty() ? "samples.shared_start" : "samples.shared_start." + p;
        const int n = static_cast<int>(s.roughness.size());
        Study::SharedStart shared;
        const auto position = [&](const toml::node &q) -> int {
          if (!q.is_number())
            r.fail(&q, key,
                   "must be true, false, one of particles.roughness or a list of them" +
                       std::string(p.empty() ? " (or a table of them per random packing)" : "") +
                       ", got " + r.type_name(q));
          const double value = r.as_number(q, key);
          for (int k = 0; k < n; ++k)
            if (s.roughness[k] == value) return k;
          r.fail(&q, key, readable(value) + " m is not one of particles.roughness (the paths listed "
                          "after the roughness named start from its path's 1 kPa start)");
        };
        if (const auto b = v.value_exact<bool>()) {
          if (*b)
            for (int k = 1; k < n; ++k) shared.sharers.push_back(k);
          shared.maker = *b ? 0 : -1;
          return shared;
        }
        if (const toml::array *list = v.as_array()) {
          // the first roughness listed makes the start, the others start from it
          if (list->size() < 2)
            r.fail(&v, key, "a list names the roughness whose start is shared, then at least one "
                            "roughness that starts from it");
          for (const toml::node &q : *list) {
            const int k = position(q);
            if (k == shared.maker || std::find(shared.sharers.begin(), shared.sharers.end(), k) !=
                                         shared.sharers.end())
              r.fail(&q, key, readable(s.roughness[k]) + " m is listed twice");
            if (shared.maker < 0)
              shared.maker = k;
            else
              shared.sharers.push_back(k);
          }
          return shared;
        }
        const int k = position(v);
        if (k + 1 == n)
          r.fail(&v, key,
                 readable(s.roughness[k]) + " m is the last of particles.roughness: no path is "
                 "listed after it to share its start");
        shared.maker = k;
        for (int j = k + 1; j < n; ++j) shared.sharers.push_back(j);
        return shared;
      },
      s.shared_start);
  // A spread of roughness lives in atom types that only the random preparation assigns: the FCC
  // lattice is built at the overlaps of one law (docs/fcc_prestress.md), and a shared start would
  // hand one roughness' types to another.
  if (m.roughness_cv > 0) {
    const toml::node *cv = r.find("particles.roughness_cv");
    if (s.has_packing("fcc"))
      r.fail(cv, "particles.roughness_cv",
             "a spread of roughness needs random packings: the FCC lattice is built at the overlaps "
             "of one law (docs/fcc_prestress.md); remove \"fcc\" from samples.packings");
    if (s.any_shared_start())
      r.fail(cv, "particles.roughness_cv",
             "a spread of roughness gives each roughness its own atom types; samples.shared_start "
             "must be false");
  }
  if (s.graded() && s.has_packing("fcc"))
    r.fail(r.find("particles.gradation"), "particles.gradation",
           "a gradation needs random packings: the FCC lattice is of one diameter; remove \"fcc\" "
           "from samples.packings");
  // The FCC lattice carries lateral stress by its in-layer rows only above what the inter-layer
  // contacts give (about sigma_z / 2, docs/anisotropic_stress.md): refused here, not in the deck.
  if (s.has_packing("fcc") && !s.ratios.isotropic())
    for (double S_q : s.roughness)
      for (double mean : s.stresses) {
        const rough::Material mq = s.material_for(S_q);
        packing::FccInput in;
        in.D = mq.D;
        in.E_star_pp = in.E_star_pw = mq.E_star();
        in.pp = mq.stages_pair();
        in.pw = mq.stages_wall();
        in.sigma = mean;
        in.ratios = s.ratios;
        in.layers_xy = s.fcc_layers[0];
        in.layers_z = s.fcc_layers[2];
        try {
          packing::fcc_prestress(in);
        } catch (const std::invalid_argument &e) {
          r.fail(r.find("stress.ratios"), "stress.ratios",
                 std::string(e.what()) + " (S_q = " + readable(S_q) + " m, mean " +
                     readable(mean) + " Pa); raise the ratio or remove \"fcc\"");
        }
      }
  // The measured critical step of the random states is 0.36-0.58 sqrt(m / k_N(10 N)) (README, time
  // step: 2.4-3.9 times 0.15), and the servo's contact damping (ratio 0.5) lowers velocity Verlet's
  // critical step by sqrt(1 + z^2) - z = 0.62, to 0.22-0.36: 0.2 is the largest fraction allowed
  // (0.3 blew up at paper scale, docs/paper/runs.md).
  s.preparation_step = r.number_or("samples.preparation_step", Study::default_preparation_step,
                                   0.01, 0.2,
                                   "[0.01, 0.2] (fraction of sqrt(m / k_N); with the servo's contact "
                                   "damping the critical step is 0.22-0.36)");
  // (from a static state the forces stay near the target's: the critical step of the paper-scale
  // states is 4 times the step at 0.15, 2.5 times with the contact damping)
  s.compression_step = r.number_or("samples.compression_step", s.preparation_step, 0.01, 0.2,
                                   "[0.01, 0.2] (fraction of sqrt(m / k_N), as preparation_step)");
  s.frictionless_end =
      r.text("samples.frictionless_end", {"held", "reached", "at_least"}, false, "held");
  s.shared_start_remade = r.boolean("samples.shared_start_remade", true);
  s.undamped_check_steps = r.integer("samples.undamped_check_steps", 0, 1000000, false,
                                     Study::default_undamped_check_steps);
  return s;
}

}  // namespace study

#endif
