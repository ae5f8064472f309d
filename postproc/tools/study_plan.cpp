// study-plan: the planner of liggghts-rough. Reads and checks study files, writes the LIGGGHTS
// include files the decks take their numbers from, writes the manifest of every state and wave it
// plans, and decides whether a finished result can be kept (study/manifest.h). The drivers in
// scripts/ call it; they do no arithmetic of their own.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/tool.h"

#include "common/csv_reader.h"
#include "common/keyvalue.h"
#include "material.h"
#include "packing/fcc_prestress.h"
#include "packing/random_sample.h"
#include "rough_law.h"
#include "study/jobs.h"
#include "study/manifest.h"
#include "study/names.h"
#include "study/study_file.h"
#include "study/type_variables.h"
#include "wave/reseat_step.h"

namespace fs = std::filesystem;
using study::exact_number;
using study::readable;
using study::short_number;

namespace {

const std::string default_study = LIGGGHTS_ROUGH_DEFAULT_STUDY;

std::vector<double> numbers_of(const std::string &list, const std::string &option) {
  std::vector<double> out;
  std::istringstream words(list);
  for (std::string w; words >> w;) {
    char *end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end == w.c_str() || *end != '\0' || !std::isfinite(v))
      throw study::Error("option " + option + ": '" + w + "' is not a finite number");
    out.push_back(v);
  }
  return out;
}

std::string shell_quote(const std::string &s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// --- LIGGGHTS include files
// -------------------------------------------------------------------------
class Include {
 public:
  explicit Include(const std::string &title) {
    text_ << "# " << title << "\n# Written by study-plan (liggghts-rough " << LIGGGHTS_ROUGH_VERSION
          << "); do not edit.\n";
  }
  void number(const std::string &name, double v, const std::string &comment) {
    text_ << "variable " << pad(name) << " index " << exact_number(v) << "   # " << comment << "\n";
  }
  // equal-style: LIGGGHTS substitutes it rounded to 15 digits (as the lattice deck has always read
  // it)
  void formula(const std::string &name, double v, const std::string &comment) {
    text_ << "variable " << pad(name) << " equal " << exact_number(v) << "   # " << comment << "\n";
  }
  void word(const std::string &name, const std::string &v, const std::string &comment) {
    text_ << "variable " << pad(name) << " index " << v << "   # " << comment << "\n";
  }
  void line(const std::string &l) { text_ << l << "\n"; }
  void text(const std::string &t) { text_ << t; }
  void material(const rough::Material &m, bool roughness = true) {
    line("# --- material (spheres: atom type 1; walls: atom type 2, R = infinity)");
    number("G_p", m.G_p, "particle shear modulus [Pa]");
    number("nu_p", m.nu_p, "particle Poisson's ratio [-]");
    number("E_p", m.E_p(), "Young's modulus 2 G_p (1 + nu_p) [Pa]");
    number("rho_p", m.rho_p, "particle density [kg/m^3]");
    number("D", m.D, "sphere diameter [m]");
    if (roughness) {
      number("S_q", m.S_q, "RMS roughness of each sphere surface [m]");
      number("S_q_wall", m.S_q_wall, "RMS roughness of the walls [m]");
    }
    word("normal_model", m.normal_model(), "LIGGGHTS normal model (law.model)");
    word("tangential_model", m.tangential_model(),
         "LIGGGHTS tangential model (law.tangential_form)");
    number("delta_1_coefficient", m.delta_1_coefficient, "delta_1 / S_q* (Eq. 14 fit: 0.82)");
    number("delta_2_coefficient", m.delta_2_coefficient, "delta_2 / S_q* (Eq. 14 fit: 1.24)");
    number("cavarretta_delta_2", m.cavarretta_delta_2,
           "delta_2 of rough/cavarretta [m] (Eq. 8; unused by rough)");
  }
  void write(const std::string &path) const {
    std::ofstream f(path);
    if (!(f << text_.str())) throw study::Error("cannot write " + path);
  }

 private:
  static std::string pad(std::string s) {
    while (s.size() < 20) s += ' ';
    return s;
  }
  std::ostringstream text_;
};

// --- manifests of the inputs
// ------------------------------------------------------------------------
toml::table state_inputs(const std::string &made_by, const std::string &study_path,
                         const rough::Material &m, double mu, const toml::table &sample,
                         double sigma, const packing::StressRatios &ratios) {
  toml::table t;
  toml::table head = study::header("state", made_by);
  head.insert("study_file", study_path);
  t.insert("manifest", head);
  t.insert("material", study::material_table(m));
  t.insert("particles", study::particles_table(m));
  t.insert("walls", toml::table{{"roughness", m.S_q_wall}});
  t.insert("law", study::law_table(m));
  t.insert("friction", toml::table{{"preparation", mu}});
  t.insert("sample", sample);
  t.insert("stress", study::stress_table(sigma, ratios));
  return t;
}

void make_parent(const std::string &prefix) {
  const fs::path p(prefix);
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
}

int print_decision(study::Decision d) {
  std::puts(d == study::Decision::keep ? "keep" : "make");
  return 0;
}

// --- subcommands
// --------------------------------------------------------------------------------------

// check: the study file alone, or with --out the study folder it will fill (refused when it holds
// another study or files that are not a study's). Legacy flags of scripts/study.sh override keys.
struct CheckOptions {
  std::string study, out, packings, roughness, stresses, dt, vtk_dt;
  std::vector<std::string> set;  // --set SECTION.KEY=VALUE (a TOML value), in order
  int layers_z = 0;
  long n = 0, seed = 0;
};

toml::table effective_study(const CheckOptions &o) {
  toml::table t = study::parse_toml(o.study);
  const auto set_array = [&](const char *section, const char *key, const toml::array &a) {
    if (!t[section].as_table()) t.insert(section, toml::table{});
    t[section].as_table()->insert_or_assign(key, a);
  };
  if (!o.packings.empty()) {
    toml::array a;
    std::istringstream w(o.packings);
    for (std::string p; w >> p;) a.push_back(p);
    set_array("samples", "packings", a);
  }
  const auto number_array = [](const std::vector<double> &v) {
    toml::array a;
    for (double x : v) a.push_back(x);
    return a;
  };
  if (!o.roughness.empty())
    set_array("particles", "roughness", number_array(numbers_of(o.roughness, "--S_q")));
  if (!o.stresses.empty())
    set_array("stress", "mean", number_array(numbers_of(o.stresses, "--sigma")));
  if (o.layers_z > 0) {
    toml::array layers;
    if (const toml::array *old = t["samples"]["fcc_layers"].as_array(); old && old->size() == 3) {
      layers.push_back(old->get(0)->value_or<int64_t>(4));
      layers.push_back(old->get(1)->value_or<int64_t>(4));
    } else {
      layers.push_back(int64_t{4});
      layers.push_back(int64_t{4});
    }
    layers.push_back(int64_t{o.layers_z});
    set_array("samples", "fcc_layers", layers);
  }
  if (o.n > 0) t["samples"].as_table()->insert_or_assign("random_particles", int64_t{o.n});
  if (o.seed > 0) t["samples"].as_table()->insert_or_assign("random_seed", int64_t{o.seed});
  const auto set_auto_or = [&](const char *key, const std::string &v) {
    if (v.empty()) return;
    if (!t["wave"].as_table()) t.insert("wave", toml::table{});
    if (v == "auto")
      t["wave"].as_table()->insert_or_assign(key, "auto");
    else
      t["wave"].as_table()->insert_or_assign(key, numbers_of(v, key).at(0));
  };
  set_auto_or("time_step", o.dt);
  set_auto_or("vtk_interval", o.vtk_dt);
  // Any key, as the study file would write it; the effective study is checked like a file after.
  for (const std::string &assignment : o.set) {
    const auto equals = assignment.find('=');
    const auto dot = assignment.find('.');
    if (equals == std::string::npos || dot == std::string::npos || dot > equals || dot == 0 ||
        dot + 1 == equals)
      throw study::Error("--set '" + assignment + "': expected SECTION.KEY=VALUE, e.g. " +
                         "law.tangential_form='\"total\"'");
    const std::string section = assignment.substr(0, dot),
                      key = assignment.substr(dot + 1, equals - dot - 1);
    toml::table value;
    try {
      value = toml::parse("value = " + assignment.substr(equals + 1));
    } catch (const toml::parse_error &) {
      throw study::Error("--set '" + assignment + "': '" + assignment.substr(equals + 1) +
                         "' is not a TOML value (strings are quoted: \"total\")");
    }
    if (!t[section].as_table()) t.insert(section, toml::table{});
    t[section].as_table()->insert_or_assign(key, *value.get("value"));
  }
  return t;
}

int check(const CheckOptions &o) {
  const study::Study plain =
      study::read_study(o.study);  // the file as written, errors with its lines
  const toml::table effective = effective_study(o);
  if (o.out.empty()) {
    std::printf("%s: valid study: %zu packing(s) x %zu roughness value(s) x %zu stress(es)\n",
                o.study.c_str(), plain.packings.size(), plain.roughness.size(),
                plain.stresses.size());
    return 0;
  }
  // The effective study (file + overrides) is written as DIR/study.toml and checked like a file.
  fs::create_directories(o.out);
  const std::string target = o.out + "/study.toml", fresh = o.out + "/study.toml.new";
  study::write_toml(
      fresh, effective,
      "effective study of this folder: " + o.study + " with the command line's overrides");
  try {
    study::read_study(fresh);
  } catch (const study::Error &e) {
    fs::remove(fresh);
    throw study::Error(std::string(e.what()) + " (after the command line's overrides of " +
                       o.study + ")");
  }
  if (fs::exists(target)) {
    const auto diff = study::differences(study::parse_toml(target), study::parse_toml(fresh));
    fs::remove(fresh);
    if (!diff.empty()) {
      std::string text = o.out + " holds another study (" + target + "):";
      for (const auto &d : diff) text += "\n  " + d;
      throw study::Error(text + "\nchoose another --out, or remove that folder to start it again");
    }
    return 0;
  }
  for (const auto &e : fs::directory_iterator(o.out)) {
    if (e.path() == fs::path(fresh)) continue;
    fs::remove(fresh);
    throw study::Error(o.out + " is not empty and holds no study.toml (e.g. " +
                       e.path().filename().string() +
                       "): not a study folder of this workflow; choose another --out");
  }
  fs::rename(fresh, target);
  return 0;
}

// get: one value of a study (lists space-separated), with the defaults of optional keys filled in.
int get(const std::string &path, const std::string &key) {
  const study::Study s = study::read_study(path);
  const auto join = [](const std::vector<double> &v) {
    std::string out;
    for (double x : v) out += (out.empty() ? "" : " ") + short_number(x);
    return out;
  };
  // a per-packing value of each random packing studied, "rdp A, rlp B"
  const auto per_random_packing = [&s](const auto &values, const auto &text) {
    std::string out;
    for (const auto &p : s.packings)
      if (p != "fcc") out += (out.empty() ? "" : ", ") + p + " " + text(values.at(p));
    return out;
  };
  std::string v;
  if (key == "particles.roughness")
    v = join(s.roughness);
  else if (key == "stress.mean")
    v = join(s.stresses);
  else if (key == "stress.ratios")
    v = short_number(s.ratios.x) + " " + short_number(s.ratios.y);
  else if (key == "samples.packings") {
    for (const auto &p : s.packings) v += (v.empty() ? "" : " ") + p;
  } else if (key == "samples.fcc_layers")
    v = std::to_string(s.fcc_layers[0]) + " " + std::to_string(s.fcc_layers[1]) + " " +
        std::to_string(s.fcc_layers[2]);
  else if (key == "samples.random_particles")  // per random packing studied: "rdp 6096, rlp 8297"
    v = per_random_packing(s.random_particles, [](long n) { return std::to_string(n); });
  else if (key == "samples.random_aspect")
    v = per_random_packing(s.random_aspect, short_number);
  else if (key == "samples.random_seed")
    v = std::to_string(s.random_seed);
  else if (key == "wave.kind")
    v = s.wave_kind;
  else if (key == "wave.direction")
    v = s.direction();
  else if (key == "wave.time_step")
    v = s.time_step.text();
  else if (key == "wave.vtk_interval")
    v = s.vtk_interval.text();
  else if (key == "wave.pulse")
    v = s.pulse;
  else if (key == "wave.critical_fraction" || key == "wave.speed_bound") {
    const auto &per = key == "wave.speed_bound" ? s.speed_bound : s.critical_fraction;
    for (const auto &p : s.packings) v += (v.empty() ? "" : ", ") + p + " " + readable(per.at(p));
  } else if (key == "wave.reseat_time" || key == "wave.reseat_damping_time")
    v = per_random_packing(key == "wave.reseat_time" ? s.reseat_time : s.reseat_damping_time,
                           [](double x) { return readable(x); });
  else if (key == "wave.reseat_relax_time" || key == "wave.reseat_relax_damping_time" ||
           key == "wave.reseat_relax_transits") {
    // only the random packings whose relaxation is given so (the damping time: given at all; empty:
    // none is)
    const bool in_seconds = key == "wave.reseat_relax_time", in_transits = key == "wave.reseat_relax_transits";
    const auto &per = in_seconds ? s.reseat_relax_time
                      : in_transits ? s.reseat_relax_transits
                                    : s.reseat_relax_damping_time;
    for (const auto &p : s.packings) {
      const bool seconds = s.reseat_relax_time.at(p) > 0, transits = s.reseat_relax_transits.at(p) > 0;
      // (the seconds' map lists the packings given in seconds, the transits' those in transits, the
      // damping time's both)
      if (p != "fcc" && ((!in_transits && seconds) || (!in_seconds && transits)))
        v += (v.empty() ? "" : ", ") + p + " " + readable(per.at(p));
    }
  }
  else if (key == "samples.shared_start_remade")
    v = s.shared_start_remade ? "true" : "false";
  else if (key == "wave.frequency")
    v = join(s.frequencies);
  else if (key == "samples.shared_start") {
    // "true" (the first roughness for all), "false", the roughness shared with those after it, or
    // the list (maker first); per packing where they differ ("rdp true, rlp [5e-7, 0, 1e-6]")
    const auto text = [&s](const study::Study::SharedStart &shared) {
      const int n = static_cast<int>(s.roughness.size());
      if (shared.maker < 0) return std::string("false");
      std::vector<int> after;
      for (int k = shared.maker + 1; k < n; ++k) after.push_back(k);
      if (shared.sharers == after) return shared.maker == 0 ? std::string("true")
                                                            : short_number(s.roughness[shared.maker]);
      std::string list = "[" + short_number(s.roughness[shared.maker]);
      for (int k : shared.sharers) list += ", " + short_number(s.roughness[k]);
      return list + "]";
    };
    std::set<std::string> values;
    for (const auto &p : s.packings)
      if (p != "fcc") values.insert(text(s.shared_start_of(p)));
    v = values.empty() ? "false" : values.size() == 1 ? *values.begin()
                                                      : per_random_packing(s.shared_start, text);
  }
  else if (key == "wave.figures")
    v = s.figures ? "true" : "false";
  else {  // any other key as the file writes it (numbers in their short form)
    const toml::table root = study::parse_toml(path);
    const toml::node *n = root.at_path(key).node();
    if (!n || n->is_table() || n->is_array())
      throw study::Error("get: " + path + " has no value '" + key + "'");
    if (const auto t = n->value_exact<std::string>())
      v = *t;
    else if (const auto d = n->value<double>())
      v = short_number(*d);
    else
      throw study::Error("get: " + path + ": '" + key + "' is not a number or a string");
  }
  std::puts(v.c_str());
  return 0;
}

// material: the include of the contact decks run by hand (tests): the study's material and law
// coefficients; the roughness is the deck's own (its sweep variable).
int material(const std::string &path, const std::string &out) {
  const study::Study s = study::read_study(path);
  Include inc("material of " + path + " (no roughness: the deck sets S_q)");
  inc.material(s.material_for(s.roughness.front()), false);
  inc.write(out);
  return 0;
}

struct StateOptions {
  std::string study = default_study, out, packing, stage;
  std::string S_q_text, previous, path;
  double sigma = 0;
  int layers_z = 0, layers_xy = 0;
  long n = -1, seed = -1;  // -1: the study's
  double aspect = -1;
  bool replace = false;
};

double S_q_of(const StateOptions &o, const study::Study &s) {
  if (o.S_q_text.empty()) {
    if (s.roughness.size() != 1)
      throw study::Error("--S_q is required: " + s.path + " lists " +
                         std::to_string(s.roughness.size()) + " roughness values");
    return s.roughness.front();
  }
  return numbers_of(o.S_q_text, "--S_q").at(0);
}

// fcc-state: the pre-stressed lattice (docs/fcc_prestress.md) of one S_q and sigma'.
int fcc_state(const StateOptions &o) {
  const study::Study s = study::read_study(o.study);
  const rough::Material m = s.material_for(S_q_of(o, s));
  packing::FccInput in;
  in.D = m.D;
  in.E_star_pp = in.E_star_pw = m.E_star();  // walls of the spheres' material (paper)
  in.pp = m.stages_pair();
  in.pw = m.stages_wall();
  in.sigma = o.sigma;
  in.ratios = s.ratios;
  in.layers_z = o.layers_z > 0 ? o.layers_z : s.fcc_layers[2];
  in.layers_xy = o.layers_xy > 0 ? o.layers_xy : s.fcc_layers[0];
  if (!(o.sigma > 0 && o.sigma <= 0.01 * m.G_p))
    throw study::Error("--sigma " + readable(o.sigma) + " Pa is outside (0, G_p/100]");
  const toml::table inputs =
      state_inputs("scripts/prepare-fcc.sh", o.study, m, s.mu_preparation,
                   toml::table{{"packing", "fcc"},
                               {"layers", toml::array{in.layers_xy, in.layers_xy, in.layers_z}}},
                   o.sigma, s.ratios);
  const study::Decision d = study::decide(o.out, inputs, o.replace, "FCC state");
  if (d == study::Decision::make) {
    make_parent(o.out);
    const packing::FccState g = packing::fcc_prestress(in);
    Include inc("FCC state " + o.out + ": pre-stressed to sigma' = " + short_number(o.sigma) +
                " Pa (docs/fcc_prestress.md)");
    inc.material(m);
    inc.number("mu", s.mu_preparation, "friction during preparation [-]");
    inc.text(study::type_variables(m, s.mu_preparation, 0));
    inc.number("sigma", o.sigma, "target mean stress p' [Pa]");
    inc.number("sigma_x", g.sigma[0], "principal stresses carried (stress.ratios) [Pa]");
    inc.number("sigma_y", g.sigma[1], "[Pa]");
    inc.number("sigma_z", g.sigma[2], "[Pa]");
    inc.number("layers_xy", in.layers_xy, "spheres per row in x and y");
    inc.number("layers_z", in.layers_z, "(001) layers");
    inc.line("# --- geometry (" + std::to_string(g.iterations) + " fixed-point iterations)");
    inc.formula("fcc_d_x", g.d_x, "in-layer centre distance, x rows [m]");
    inc.formula("fcc_d_y", g.d_y, "in-layer centre distance, y rows [m]");
    inc.formula("fcc_h", g.h, "layer spacing [m]");
    inc.formula("fcc_z_first", g.z_first, "first layer centre above the bottom wall [m]");
    inc.formula("fcc_H", g.H, "wall separation [m]");
    inc.formula("fcc_L_x", g.L_x, "periodic box side in x [m]");
    inc.formula("fcc_L_y", g.L_y, "periodic box side in y [m]");
    inc.formula("fcc_N_x", g.N_x, "in-layer contact force, x rows [N]");
    inc.formula("fcc_N_y", g.N_y, "in-layer contact force, y rows [N]");
    inc.formula("fcc_N_out", g.N_out, "inter-layer contact force [N]");
    inc.formula("fcc_N_wall", g.N_wall, "wall contact force [N]");
    inc.formula("fcc_delta_x", g.delta_x, "[m]");
    inc.formula("fcc_delta_y", g.delta_y, "[m]");
    inc.formula("fcc_delta_out", g.delta_out, "[m]");
    inc.formula("fcc_delta_wall", g.delta_wall, "[m]");
    inc.formula("fcc_sigma_xx", packing::fcc_sigma_xx(in, g),
                "Love-Weber sigma_xx of the construction [Pa]");
    inc.formula("fcc_sigma_yy", packing::fcc_sigma_yy(in, g),
                "Love-Weber sigma_yy of the construction [Pa]");
    inc.write(o.out + ".inputs.liggghts");
    study::write_toml(o.out + ".inputs.toml", inputs,
                      "inputs of an unfinished state (study-plan finish makes it the manifest)");
  }
  return print_decision(d);
}

// The cloud's sphere templates: one of diameter D, or one per size class of a gradation with its
// mass fraction (LIGGGHTS' particledistribution/discrete weighs by mass). Seeds: the deck's for
// the first template and the distribution, then the primes above them.
void write_cloud_sizes(const std::string &path, const study::Study &s, const rough::Material &m,
                       long insertion_seed) {
  std::ofstream f(path);
  f << "# the cloud's sphere templates (study-plan random-stage; docs/gradation.md)\n";
  std::vector<std::pair<double, double>> classes;  // diameter, mass fraction
  if (s.graded())
    for (const auto &c : s.size_classes) classes.emplace_back(c.d, c.mass_fraction);
  else
    classes.emplace_back(m.D, 1.0);
  long seed = study::deck_seeds[0];
  std::string weights;
  for (std::size_t i = 0; i < classes.size(); ++i) {
    if (i > 0)
      do ++seed;
      while (!study::is_prime(seed) || seed == study::deck_seeds[1] || seed == insertion_seed);
    const std::string id = i == 0 ? "cloud_template" : "cloud_template_" + std::to_string(i + 1);
    f << "fix      " << id << " all particletemplate/sphere " << seed
      << " atom_type 1 density constant ${rho_p} radius constant "
      << (s.graded() ? study::exact_number(classes[i].first / 2) : std::string("${R}")) << "\n";
    weights += " " + id + " " + (s.graded() ? study::exact_number(classes[i].second) : "1.0");
  }
  f << "fix      cloud_sizes all particledistribution/discrete " << study::deck_seeds[1] << " "
    << classes.size() << weights << "\n";
  if (!f) throw study::Error("cannot write " + path);
}

// random-stage: one stage of a random preparation path (scripts/prepare-random.sh).
int random_stage(const StateOptions &o) {
  const study::Study s = study::read_study(o.study);
  const rough::Material m = s.material_for(S_q_of(o, s));
  if (o.packing != "rdp" && o.packing != "rlp")
    throw study::Error("--packing must be rdp or rlp, got '" + o.packing + "'");
  const bool frictionless =
      o.stage.size() > 13 && o.stage.compare(o.stage.size() - 13, 13, "_frictionless") == 0;
  const double sigma =
      numbers_of(frictionless ? o.stage.substr(0, o.stage.size() - 13) : o.stage, "--stage").at(0);
  // the path's 1 kPa start: the cloud, RDP's frictionless stage and its static state
  const bool start = sigma == 1e3;
  // The path rises from its 1 kPa start: each stage above the one before, except RDP's frictional
  // 1 kPa after the frictionless one. (A stress at or below the start would remake a state of the
  // path under another name.)
  {
    std::istringstream words(o.path.empty() ? o.stage : o.path);
    std::string word, before;
    double sigma_before = 0;
    bool frictionless_before = false;
    for (; words >> word; before = word) {
      const bool f =
          word.size() > 13 && word.compare(word.size() - 13, 13, "_frictionless") == 0;
      const double v = numbers_of(f ? word.substr(0, word.size() - 13) : word, "--path").at(0);
      if (!before.empty() && !(v > sigma_before || (frictionless_before && !f && v == sigma_before)))
        throw study::Error("--path '" + o.path + "': stage " + word + " follows " + before +
                           "; a random path rises from its 1 kPa start, so its stresses must lie "
                           "above 1e3 Pa and rise");
      sigma_before = v;
      frictionless_before = f;
    }
  }
  const bool first = o.previous.empty();
  if ((o.n == -1 && !s.random_particles.count(o.packing)) ||
      (o.aspect == -1 && !s.random_aspect.count(o.packing)))
    throw study::Error(o.study + ": samples.random_particles and samples.random_aspect give no "
                       "sample for the packing '" + o.packing + "' (add it to their tables, or "
                       "give --n and --aspect)");
  const long n = o.n != -1 ? o.n : s.random_particles.at(o.packing);
  const double aspect = o.aspect != -1 ? o.aspect : s.random_aspect.at(o.packing);
  const long seed = o.seed != -1 ? o.seed : s.random_seed;
  if (n < 10 || n > 100000000)
    throw study::Error("--n must be an integer in [10, 1e8], got " + std::to_string(n));
  if (!(aspect >= 0.5 && aspect <= 100))
    throw study::Error("--aspect must be a number in [0.5, 100], got " + readable(aspect));
  if (!study::is_prime(seed) || seed <= 10000)
    throw study::Error("--seed must be a prime above 10000 (LIGGGHTS' requirement), got " +
                       std::to_string(seed));
  for (long t : study::deck_seeds)
    if (seed == t)
      throw study::Error(
          "--seed " + std::to_string(seed) +
          " is used by the deck's sphere template or size distribution; choose another prime");
  // friction: RDP frictionless to 1 kPa, then mu_preparation; RLP mu_preparation throughout (paper)
  const double mu = (first && o.packing == "rdp") ? 0.0 : s.mu_preparation;

  toml::array path;
  std::istringstream stages(o.path.empty() ? o.stage : o.path);
  for (std::string w; stages >> w;) path.push_back(w);
  toml::table sample{
      {"packing", o.packing}, {"particles", n}, {"aspect", aspect}, {"seed", seed}, {"path", path}};
  // a gradation's size classes (recorded only when graded, so states of one diameter stay valid)
  if (s.graded()) {
    toml::array classes;
    for (const auto &c : s.size_classes) classes.push_back(toml::array{c.d, c.mass_fraction});
    sample.insert("size_classes", classes);
  }
  // the start at preparation_step, the compressions of a static state to the study's stresses at
  // compression_step; recorded only when it is not the step every earlier state was made with, so
  // those stay valid
  const double step_fraction = start ? s.preparation_step : s.compression_step;
  if (step_fraction != study::Study::default_preparation_step)
    sample.insert("preparation_step", step_fraction);
  // RDP's frictionless stage ends once its stress reached 1 kPa (samples.frictionless_end); recorded
  // only then, so the states held there before stay valid
  const bool end_on_reaching = frictionless && s.frictionless_end != "held";
  if (end_on_reaching) sample.insert("frictionless_end", s.frictionless_end);
  // the undamped check's length (samples.undamped_check_steps): the same state, but checked
  // otherwise, so recorded when it is not the 2,000 steps every earlier state was checked with
  const bool undamped_check = s.undamped_check_steps > 0;
  if (s.undamped_check_steps != study::Study::default_undamped_check_steps)
    sample.insert("undamped_check_steps", s.undamped_check_steps);
  const rough::Stages st = m.stages_pair();
  // Relaxation steps per servo update: about 1.2 transits of a shear wave through the sample.
  // Length at aspect ratio a and solid fraction 0.62 (packing/random_sample.h): L/D = (a^2 n (pi/6) / 0.62)^(1/3); with the
  // step below (dt = 0.15 sqrt(m / k_N(10 N))) and V_S about 0.5 D sqrt(k_N(N) / m) (measured on
  // the random packings) a transit takes (2 / 0.15) 10^(1/6) L/D = 19.6 L/D steps for Hertzian
  // contacts; 23.5 L/D, at least 1,300 steps. (The rounding of each number as the shell driver
  // used to write it.)
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4g", packing::sample_length_of(n, aspect));
  const double L_over_D = std::strtod(buffer, nullptr);
  // (at another step fraction f the same relaxation time takes 0.15 / f times the steps)
  const double per_step = study::Study::default_preparation_step / step_fraction;
  long chunk = std::max(static_cast<long>(1300 * per_step),
                        static_cast<long>(23.5 * L_over_D * per_step));
  // Servo reference overlap at N = sigma' D^2, and dt = 0.15 sqrt(m / k_N) with k_N at 10 sigma'
  // D^2. Margin: critical-timestep on the 2,000-sphere RLP state at 1 kPa gives 3.2e-6 s, 0.62 of
  // that with the contact damping ratio 0.5, against dt = 8.3e-7 s here; the margin lasts up to
  // about 60 times the target stress (docs/critical_timestep.md).
  const auto rounded = [&](const char *format, double v) {
    std::snprintf(buffer, sizeof buffer, format, v);
    return std::strtod(buffer, nullptr);
  };
  const double N = rounded("%.10g", sigma * m.D * m.D),
               N_high = rounded("%.10g", 10 * sigma * m.D * m.D);
  const double delta_target =
      rounded("%.10g", rough::overlap_at(st, m.E_star(), m.R_star_pair(), N));
  const double delta_high =
      rounded("%.10g", rough::overlap_at(st, m.E_star(), m.R_star_pair(), N_high));
  // (a spread of roughness: k_N of the smoothest pair of types at that force, the stiffest contact)
  const rough::Stages stiffest = m.stages_smoothest_pair();
  const double delta_stiffest =
      m.roughness_spread()
          ? rounded("%.10g", rough::overlap_at(stiffest, m.E_star(), m.R_star_pair(), N_high))
          : delta_high;
  const double k = rounded(
      "%.10g", rough::normal_contact(stiffest, m.E_star(), m.R_star_pair(), delta_stiffest).k_N);
  double dt = rounded("%.3g", step_fraction * std::sqrt(m.mass() / k));
  // A gradation: the smallest spheres set the step (their mass against the stiffness of a contact
  // of two of them at the same force, the stiffest case: docs/gradation.md); the servo's relaxation
  // per update keeps its physical length, so its steps grow by the same factor.
  double steps_per_dt = 1.0;
  if (s.graded()) {
    const double d_min = s.size_classes.front().d, R_min = d_min / 4;
    const double m_min = m.rho_p * M_PI * d_min * d_min * d_min / 6;
    const double delta_min = rough::overlap_at(stiffest, m.E_star(), R_min, N_high);
    const double k_min = rough::normal_contact(stiffest, m.E_star(), R_min, delta_min).k_N;
    const double dt_min = rounded("%.3g", step_fraction * std::sqrt(m_min / k_min));
    if (dt_min < dt) {
      steps_per_dt = dt / dt_min;
      dt = dt_min;
      chunk = std::lround(chunk * steps_per_dt);
    }
  }
  // A compression from a saved, jammed state starts the servo at the affine Newton gain (derived in
  // docs/servo_gain.md): g = N / (k_N delta) at the target's mean contact force N = sigma' D^2 (2/3
  // for Hertz), the overlaps moved per unit relative stress error if every contact followed the strain
  // affinely. A cloud and a stage at the previous state's stress (RDP's 1 kPa with friction) keep the
  // deck's cautious 0.2: near jamming the response is far from affine. Recorded in the manifest, so
  // states made with the earlier fixed start are not taken for these.
  // Such a stage also damps every sphere with the time constant that damps the sample's fundamental
  // mode critically, tau = t_transit / (2 pi) (t_transit = chunk dt / 1.2, the shear wave's transit
  // above; docs/servo_gain.md): the net contact force then decays within about three updates instead
  // of shrinking by 0.7 per update under the weak tau_damp = 1e-3 s (measured: 2,000 RDP spheres at 1
  // MPa, 3 updates instead of 7). A cloud, and a stage near jamming, keep the weak damping: there the
  // spheres must rearrange freely.
  double gain_start = 0, damping_time = 0;  // 0: the deck's defaults
  if (!first) {
    const double sigma_before =
        study::state_stress(study::read_manifest(o.previous), o.previous + ".manifest.toml");
    if (sigma > sigma_before) {
      gain_start = rounded(
          "%.4g", N / (rough::normal_contact(st, m.E_star(), m.R_star_pair(), delta_target).k_N *
                       delta_target));
      damping_time = rounded("%.3g", chunk * dt / (1.2 * 2 * M_PI));
      sample.insert("servo_gain_start", gain_start);
      sample.insert("servo_damping_time", damping_time);
    }
  }
  std::string z_top_text = "0";
  if (!first) {
    sample.insert("previous_state", study::file_digest(o.previous + ".atoms.dump"));
    z_top_text =
        keyvalue::File(o.previous + ".walls.txt").text("z_top");  // as written, to all its digits
  }
  // The path's 1 kPa start is isotropic (the paper's jamming); the study's stress.ratios shape every
  // stage above it.
  const packing::StressRatios ratios = sigma > 1e3 ? s.ratios : packing::StressRatios{};
  const std::array<double, 3> principal = packing::principal_stresses(sigma, ratios);
  toml::table inputs =
      state_inputs("scripts/prepare-random.sh", o.study, m, mu, sample, sigma, ratios);
  const study::Decision d = study::decide(o.out, inputs, o.replace, "random state");
  if (d == study::Decision::make) {
    make_parent(o.out);
    // Acceptance: the frictionless start is not held to equilibrium (barely jammed frictionless
    // packings creep); the 1 kPa start stays within 3 % undamped; every state of the paper within 1
    // %.
    const double tolerance = frictionless ? 0.03 : 0.008,
                 settle = frictionless ? 1.0 : (start ? 0.03 : 0.01);
    const double check_tolerance = start ? 0.03 : 0.01;

    Include inc("random stage " + o.out + ": " + o.packing + ", sigma' = " + short_number(sigma) +
                " Pa" + (frictionless ? ", frictionless" : ""));
    inc.material(m);
    inc.number("mu", mu, "friction in this stage [-]");
    inc.text(study::type_variables(m, mu, seed));
    inc.number("sigma", sigma, "target mean stress p' [Pa]");
    inc.number("sigma_x", principal[0], "the servo's principal stress targets (stress.ratios) [Pa]");
    inc.number("sigma_y", principal[1], "[Pa]");
    inc.number("sigma_z", principal[2], "[Pa]");
    inc.number("n_particles", n, "spheres");
    inc.number("aspect", aspect, "cloud length / width");
    inc.number("seed", seed, "insertion seed (a prime > 10000)");
    // the cloud's sphere templates and their distribution (decks/include/random_cloud.liggghts)
    inc.word("cloud_sizes", o.out + ".cloud.liggghts", "the cloud's sphere templates (written here)");
    // (one size: D's own text and the deck's R, so that the cloud is the one made before gradations)
    inc.number("cloud_volume_D", s.graded() ? packing::volume_mean(s.size_classes) : m.D,
               "diameter of the mean sphere volume (number mean of d^3, cube-rooted) [m]");
    inc.word("cloud_margin",
             s.graded() ? study::exact_number(s.size_classes.back().d / 2) : std::string("v_R"),
             "largest radius: the cloud keeps this clear of the walls [m]");
    if (first) write_cloud_sizes(o.out + ".cloud.liggghts", s, m, seed);
    inc.word("start", first ? "random_cloud" : "random_resume",
             "the cloud, or the previous saved state");
    inc.word("restart_in", first ? "none" : o.previous + ".restart", "previous state");
    inc.word("z_top_start", z_top_text, "top wall height of the previous state [m]");
    inc.number("dt", dt,
               rough::Material::number(step_fraction) + " sqrt(m / k_N(10 sigma' D^2)) [s] (samples.preparation_step)");
    inc.number("chunk", chunk,
               "relaxation steps between servo updates (about 1.2 shear-wave transits)");
    inc.number("chunk_loose", static_cast<double>(static_cast<long>(200 * per_step * steps_per_dt)),
               "steps between servo updates before a contact network exists (200 at 0.15)");
    inc.number("delta_target", delta_target, "contact overlap at N = sigma' D^2 [m]");
    inc.number("tolerance", tolerance, "relative stress error accepted by the servo");
    if (gain_start > 0) {
      inc.number("gain_start", gain_start,
                 "first servo gain: N / (k_N delta) at N = sigma' D^2, the affine Newton step");
      inc.number("tau_damp", damping_time,
                 "viscous damping time of the servo: the fundamental mode critically damped [s]");
    }
    inc.number("settle_tolerance", settle, "relative stress error allowed over the undamped steps");
    // the undamped check after saving keeps its physical length as the step changes (the state is
    // saved before it, so it checks, it does not make)
    inc.number("settle_steps",
               static_cast<double>(std::lround(static_cast<double>(s.undamped_check_steps) *
                                               per_step * steps_per_dt)),
               "undamped steps after saving that must keep the stresses (samples.undamped_check_steps "
               "at 0.15; 0: no check)");
    if (frictionless) {
      inc.number("max_unbalanced", 5e-2, "net contact force / mean contact force accepted");
      inc.number("max_ke_ratio", 1e300, "kinetic / elastic energy accepted (none: a start)");
      if (end_on_reaching) {
        const bool within = s.frictionless_end == "reached";
        inc.number("end_on_reaching", within ? 1 : 2,
                   std::string("the stage ends once the jammed packing's mean stress is ") +
                       (within ? "within the tolerance of sigma'" : "at least sigma' less the tolerance") +
                       " (samples.frictionless_end = " + s.frictionless_end + ")");
      }
    }
    inc.write(o.out + ".inputs.liggghts");
    toml::table acceptance{{"equilibrium", !frictionless},
                           {"tolerance", check_tolerance},
                           {"max_unbalanced", 1e-3}};
    if (!undamped_check) acceptance.insert("undamped_check", false);
    inputs.insert("acceptance", acceptance);
    study::write_toml(o.out + ".inputs.toml", inputs,
                      "inputs of an unfinished state (study-plan finish makes it the manifest)");
    std::fprintf(stderr, "stage %s: mu = %s, dt = %s s, %ld steps per servo update, %ld spheres\n",
                 o.stage.c_str(), readable(mu).c_str(), readable(dt).c_str(), chunk, n);
  }
  return print_decision(d);
}

// wave: the manifest of a wave run through a saved state; the numbers of the run are planned later
// by wave-plan (they need the state's critical time step, which is computed only when the run is
// made).
struct WaveOptions {
  std::string state, out, study, packing, S_q, sigma, direction, dt, vtk_dt, pulse, f, A, cycles,
      mu, reseat_max, reseat_quiet, reseat_step, reseat_tau, relax_time, relax_transits, relax_tau,
      energy_dt;
  bool replace = false;
};

int plan_wave(const WaveOptions &o) {
  const toml::table state = study::read_manifest(o.state);
  const std::string state_manifest = o.state + ".manifest.toml";
  if (state["manifest"]["kind"].value_or<std::string>("") != "state")
    throw study::Error(state_manifest + ": not the manifest of a state");
  const rough::Material m = study::read_material(state, state_manifest);
  const std::string packing = study::state_packing(state, state_manifest);
  const double sigma = study::state_stress(state, state_manifest);
  // What the state knows is not asked again; a flag that repeats it must agree.
  const auto agree = [&](const std::string &flag, const std::string &given, double known) {
    if (given.empty()) return;
    const double v = numbers_of(given, flag).at(0);
    if (v != known)
      throw study::Error(flag + " " + given + " differs from the state's " + readable(known) +
                         " (" + state_manifest + "); omit " + flag);
  };
  agree("--S_q", o.S_q, m.S_q);
  agree("--sigma", o.sigma, sigma);
  const std::string kind = packing == "fcc" ? "fcc" : "random";
  if (!o.packing.empty() && o.packing != kind)
    throw study::Error("--packing " + o.packing + " differs from the state's " + packing + " (" +
                       state_manifest + "); omit --packing");
  if (fs::weakly_canonical(o.out) == fs::weakly_canonical(o.state))
    throw study::Error(
        "--out " + o.out +
        " is the state itself: its walls.txt and log would be overwritten; choose another --out");
  if (fs::exists(o.out + ".manifest.toml") &&
      study::read_manifest(o.out)["manifest"]["kind"].value_or<std::string>("") != "wave")
    throw study::Error("--out " + o.out +
                       " is the prefix of a saved state, not of a wave; choose another --out");

  const study::Study s = study::read_study(o.study.empty() ? default_study : o.study);
  const auto number = [&](const std::string &text, double fallback, const char *flag, double lo,
                          double hi) {
    if (text.empty()) return fallback;
    const double v = numbers_of(text, flag).at(0);
    if (!(v >= lo && v <= hi))
      throw study::Error(std::string(flag) + " " + text + " is outside [" + readable(lo) + ", " +
                         readable(hi) + "]");
    return v;
  };
  const std::string direction = o.direction.empty() ? s.direction() : o.direction;
  if (direction != "x" && direction != "y" && direction != "z")
    throw study::Error("--direction must be x or y (S-wave) or z (P-wave), got '" + direction + "'");
  const std::string pulse = o.pulse.empty() ? s.pulse : o.pulse;
  if (pulse != "cosine" && pulse != "hann")
    throw study::Error("--pulse must be cosine or hann, got '" + pulse + "'");
  const double f = number(o.f, s.frequency, "--f", 1, 1e9);
  const double A = number(o.A, 0.5 * s.double_amplitude, "--A", 1e-15, 1e-3 * m.D);
  const double cycles = number(o.cycles, s.cycles, "--cycles", 1, 100);
  const double mu = number(o.mu, s.mu_wave, "--mu", 0, 10);
  // Random states were saved on primitive walls and are re-seated on the mesh walls first (damped
  // relaxation, wave-plan): wave.reseat_time, 2 ms by default (100 damping times), or, with
  // reseat_quiet > 0, until the sample's kinetic energy is below that fraction of the work the pulse
  // will do on it (W of the deck's stability guard), for at most reseat_max_time. Not the default:
  // at 1 % of W the paper-scale RDP V_S were within 0.025 % of the 2 ms ones, but a 2,000-sphere RLP
  // state at 0.1 MPa (S_q = 0.5 um), whose received signal is weak, then gave a V_S,P-P 35 % off its
  // V_S,dL/dt: what is quiet enough depends on the receiver, not on the pulse (docs/paper/runs.md,
  // fourteenth session).
  const double reseat_max =
      number(o.reseat_max, kind == "random" ? s.reseat_time.at(packing) : 0, "--reseat-max-time", 0, 1);
  const double reseat_quiet = number(o.reseat_quiet, 0, "--reseat-quiet", 0, 1);
  // The re-seating's step rule (wave/reseat_step.h): the study's wave.reseat_step, half_critical by
  // default; "damping", the rule of the waves made before it, is written as they have it, without
  // the key.
  const std::string reseat_step = o.reseat_step.empty() ? s.reseat_step : o.reseat_step;
  if (!wave::is_reseat_rule(reseat_step))
    throw study::Error(std::string("--reseat-step must be ") + wave::reseat_rule_names + ", got '" +
                       reseat_step + "'");
  const double reseat_tau =
      number(o.reseat_tau, s.reseat_damping_time.at(packing), "--reseat-damping-time", 1e-6, 1e-3);
  if (reseat_max > 0 && !wave::reseat_settles(reseat_tau, reseat_max))
    throw study::Error("--reseat-damping-time " + readable(reseat_tau) +
                       " s is more than a tenth of the re-seating (" + readable(reseat_max) +
                       " s): the damping would not act long enough to settle the sample");
  // The slow modes' relaxation before it (wave/reseat_step.h), only where there is a re-seating.
  const double relax_time = reseat_max > 0 ? number(o.relax_time, s.reseat_relax_time.at(packing),
                                                    "--reseat-relax-time", 0, 1e-2)
                                           : 0;
  const double relax_transits =
      reseat_max > 0 ? number(o.relax_transits, s.reseat_relax_transits.at(packing),
                              "--reseat-relax-transits", 0, 20)
                     : 0;
  if (relax_time > 0 && relax_transits > 0)
    throw study::Error("the relaxation is given in seconds (" + readable(relax_time) +
                       ") and in transits (" + readable(relax_transits) +
                       "): give one of --reseat-relax-time and --reseat-relax-transits (or of the "
                       "study's wave.reseat_relax_time and wave.reseat_relax_transits)");
  const double relax_tau = number(o.relax_tau, s.reseat_relax_damping_time.at(packing),
                                  "--reseat-relax-damping-time", 1e-6, 1e-3);
  if (relax_time > 0 && !wave::reseat_settles(relax_tau, relax_time))
    throw study::Error("--reseat-relax-damping-time " + readable(relax_tau) +
                       " s is more than a tenth of the relaxation (" + readable(relax_time) +
                       " s): the damping would not act long enough to relax the sample");
  const double energy_dt = number(o.energy_dt, 0, "--energy-dt", 0, 1);
  const auto auto_or = [&](const std::string &text, const study::AutoOr &fallback, const char *flag,
                           double lo, double hi) {
    if (text.empty()) return fallback.text();
    if (text == "auto") return std::string("auto");
    return short_number(number(text, 0, flag, lo, hi));
  };
  const std::string dt = auto_or(o.dt, s.time_step, "--dt", 1e-14, 1e-3);
  const std::string vtk = auto_or(o.vtk_dt, s.vtk_interval, "--vtk-dt", 0, 1);
  if (dt != "auto" && 1.0 / (f * std::strtod(dt.c_str(), nullptr)) < 20)
    throw study::Error("--dt " + dt + " s resolves the period 1/f = " + readable(1 / f) +
                       " s with fewer than 20 steps");

  toml::table t;
  toml::table head = study::header("wave", "scripts/wave.sh");
  t.insert("manifest", head);
  t.insert("state", toml::table{{"prefix", o.state},
                                {"digest", study::file_digest(o.state + ".atoms.dump")}});
  t.insert("material", study::material_table(m));
  t.insert("particles", study::particles_table(m));
  t.insert("walls", toml::table{{"roughness", m.S_q_wall}});
  t.insert("law", study::law_table(m));
  t.insert("sample", toml::table{{"packing", packing}});
  t.insert("stress", study::stress_table(sigma, study::state_ratios(state, state_manifest)));
  t.insert("wave", toml::table{{"direction", direction},
                               {"frequency", f},
                               {"amplitude", A},
                               {"pulse", pulse},
                               {"cycles", cycles},
                               {"friction", mu},
                               {"time_step", dt},
                               {"vtk_interval", vtk},
                               {"energy_interval", energy_dt}});
  // The fixed re-seating keeps the key it always had, so that the waves made before the quiet
  // criterion existed are the same inputs (a resumed study keeps them); the criterion adds its own.
  if (reseat_quiet > 0) {
    t["wave"].as_table()->insert("reseat_max_time", reseat_max);
    t["wave"].as_table()->insert("reseat_quiet", reseat_quiet);
  } else {
    t["wave"].as_table()->insert("reseat_time", reseat_max);
  }
  if (reseat_max > 0 && reseat_step != "damping")
    t["wave"].as_table()->insert("reseat_step", reseat_step);
  if (reseat_max > 0 && reseat_tau != wave::default_reseat_tau)  // (wave/reseat_step.h)
    t["wave"].as_table()->insert("reseat_damping_time", reseat_tau);
  if (relax_time > 0 || relax_transits > 0) {  // named only where there is one: the waves without
                                               // it stay the same inputs
    if (relax_time > 0) t["wave"].as_table()->insert("reseat_relax_time", relax_time);
    if (relax_transits > 0) t["wave"].as_table()->insert("reseat_relax_transits", relax_transits);
    t["wave"].as_table()->insert("reseat_relax_damping_time", relax_tau);
  }
  // the simulated time: two transits at this fraction of the analytic V (wave-plan)
  t["wave"].as_table()->insert("speed_bound", s.speed_bound.at(packing));
  if (dt == "auto")  // the step is this fraction of the state's critical step (wave-plan)
    t["wave"].as_table()->insert("critical_fraction", s.critical_fraction.at(packing));
  const study::Decision d = study::decide(o.out, t, o.replace, "wave run");
  if (d == study::Decision::make) {
    fs::create_directories(fs::path(o.out).has_parent_path() ? fs::path(o.out).parent_path()
                                                             : fs::path("."));
    study::write_toml(o.out + ".inputs.toml", t,
                      "inputs of an unfinished wave run (study-plan finish makes it the manifest)");
  }
  return print_decision(d);
}

// finish: the result is complete; its inputs become its manifest (with the digest of a state's
// atoms).
int finish(const std::string &prefix) {
  const std::string inputs = prefix + ".inputs.toml";
  if (!fs::exists(inputs))
    throw study::Error(inputs + ": no planned inputs to finish (run the planner first)");
  toml::table t = study::parse_toml(inputs);
  if (fs::exists(prefix + ".atoms.dump") &&
      t["manifest"]["kind"].value_or<std::string>("") == "state")
    t.insert_or_assign("products",
                       toml::table{{"atoms_digest", study::file_digest(prefix + ".atoms.dump")}});
  study::write_toml(prefix + ".manifest.toml", t,
                    "manifest: what this result was made from (liggghts-rough)");
  fs::remove(inputs);
  return 0;
}

using study::Job;
using study::jobs_of;

// jobs: the study's work as shell assignments, one job a line (scripts/study.sh evals each line);
// a preparation's start= is the state a random path starts from (samples.shared_start) or empty:
//   --kind wave         packing, S_q, sigma, state, wave (the main frequency's)
//   --kind forces       states and labels of the smooth states at the lowest stress (Fig. 9)
//   --kind run          the order study.sh runs them in: each preparation (step=prepare) followed by
//                       the waves through its states (step=wave, with number= and total= of all
//                       waves), so a long study has finished records early
int jobs(const std::string &path, const std::string &out, const std::string &kind) {
  const study::Study s = study::read_study(path);
  const auto all = jobs_of(s, out);
  if (kind == "wave") {
    for (const auto &j : all)
      std::printf("packing=%s S_q=%s sigma=%s state=%s wave=%s\n", j.packing.c_str(), j.S_q.c_str(),
                  j.sigma.c_str(), shell_quote(j.state).c_str(), shell_quote(j.wave).c_str());
  } else if (kind == "run") {
    std::size_t number = 0;
    const std::size_t total = all.size() * (s.frequencies.size() + s.wave_kinds.size() - 1);
    // each packing's paths in roughness order, but the path whose start others share first
    std::vector<const Job *> paths;
    for (const auto &j : all)
      if (j.sigma == short_number(s.stresses.front())) paths.push_back(&j);
    const auto makes_start = [&](const Job *j) {
      if (j->packing == "fcc" || !s.shares_start(j->packing)) return false;
      return j->S_q_m == s.roughness[s.shared_start_of(j->packing).maker];
    };
    const auto packing_position = [&](const Job *j) {
      return std::find(s.packings.begin(), s.packings.end(), j->packing) - s.packings.begin();
    };
    std::stable_sort(paths.begin(), paths.end(), [&](const Job *a, const Job *b) {
      if (packing_position(a) != packing_position(b)) return packing_position(a) < packing_position(b);
      return makes_start(a) && !makes_start(b);
    });
    for (const Job *path : paths) {
      const Job &p = *path;
      std::printf("step=prepare packing=%s S_q=%s folder=%s start=%s\n", p.packing.c_str(),
                  p.S_q.c_str(), shell_quote(p.folder).c_str(), shell_quote(p.start).c_str());
      const auto wave_line = [&](const Job &j, double f, const std::string &kind,
                                 const std::string &wave) {
        std::printf(
            "step=wave number=%zu total=%zu packing=%s S_q=%s sigma=%s f=%s kind=%s direction=%s "
            "state=%s wave=%s\n",
            ++number, total, j.packing.c_str(), j.S_q.c_str(), j.sigma.c_str(),
            short_number(f).c_str(), kind.c_str(), study::Study::direction_of(kind).c_str(),
            shell_quote(j.state).c_str(), shell_quote(wave).c_str());
      };
      for (const auto &j : all)
        if (j.packing == p.packing && j.S_q == p.S_q) {
          for (const auto &[f, wave] : j.sweep) wave_line(j, f, s.wave_kind, wave);
          for (const auto &[kind, wave] : j.kinds) wave_line(j, s.frequency, kind, wave);
        }
    }
  } else if (kind == "forces") {
    std::string states, labels;
    for (const auto &j : all)
      if (j.S_q == short_number(s.roughness.front()) &&
          j.sigma == short_number(s.stresses.front())) {
        states += (states.empty() ? "" : ",") + j.state;
        labels += (labels.empty() ? "" : ",") + j.packing;
      }
    std::printf("states=%s labels=%s\n", shell_quote(states).c_str(), shell_quote(labels).c_str());
  } else {
    throw study::Error("jobs: --kind must be wave, run or forces, got '" + kind + "'");
  }
  return 0;
}

// collect: DIR/results.csv from the study's own states and waves (each must be finished: a
// manifest), read by column name. Nothing else in the folder is picked up.
int collect(const std::string &path, const std::string &out) {
  const study::Study s = study::read_study(path);
  const std::string results = out + "/results.csv";
  std::ofstream f(results + ".part");
  f << "packing,S_q,sigma,layers,void_ratio,C_N,V_pp,V_dl,V_xc,cutoff_Hz\n";
  for (const auto &j : jobs_of(s, out)) {
    study::read_manifest(j.state);
    study::read_manifest(j.wave);
    const csv::Table summary(j.state + ".summary.csv");
    const csv::Table velocity(j.wave + ".velocity.csv"), cutoff(j.wave + ".cutoff.csv");
    const auto velocity_of = [&](const std::string &method) {
      for (std::size_t r = 0; r < velocity.rows(); ++r)
        if (velocity.text(r, "method") == method)
          return velocity.text(r, "status") == "ok" ? velocity.text(r, "V_m_per_s") : std::string();
      throw study::Error(j.wave + ".velocity.csv: no row for method " + method);
    };
    const std::string cut = cutoff.text(0, "status") == "ok" ? cutoff.text(0, "cutoff_Hz") : "";
    f << j.packing << "," << j.S_q << "," << j.sigma << ","
      << (j.packing == "fcc" ? std::to_string(s.fcc_layers[2]) : "0") << ","
      << summary.text(0, "void_ratio") << "," << summary.text(0, "C_N") << "," << velocity_of("p-p")
      << "," << velocity_of("dl-dt") << "," << velocity_of("xcorr") << "," << cut << "\n";
  }
  f.close();
  if (!f) throw study::Error("cannot write " + results);
  fs::rename(results + ".part", results);
  return 0;
}

int compare(const std::string &a, const std::string &b) {
  const auto diff = study::differences(study::parse_toml(a), study::parse_toml(b));
  for (const auto &d : diff) std::puts(d.c_str());
  return diff.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "study-plan: checks study files, plans states and waves (include files, manifests) and "
      "decides what a rerun keeps"};
  app.name("study-plan");
  app.require_subcommand(1);

  CheckOptions co;
  CLI::App *c = app.add_subcommand(
      "check", "check a study file; with --out, the folder it fills (writes DIR/study.toml)");
  c->add_option("study", co.study, "study file (TOML)")->required();
  c->add_option("--out", co.out, "study folder");
  c->add_option("--packings", co.packings, "override samples.packings (space-separated)");
  c->add_option("--S_q", co.roughness, "override particles.roughness [m] (space-separated)");
  c->add_option("--sigma", co.stresses, "override stress.mean [Pa] (space-separated)");
  c->add_option("--layers-z", co.layers_z, "override the third entry of samples.fcc_layers")
      ->check(CLI::Range(2, 100000));
  c->add_option("--n", co.n, "override samples.random_particles")
      ->check(CLI::Range(10L, 100000000L));
  c->add_option("--seed", co.seed,
                "override samples.random_seed (another realisation of the random packings)")
      ->check(CLI::Range(1L, 2147483647L));
  c->add_option("--dt", co.dt, "override wave.time_step (auto or s)");
  c->add_option("--vtk-dt", co.vtk_dt, "override wave.vtk_interval (auto or s)");
  c->add_option("--set", co.set,
                "override any key: SECTION.KEY=VALUE, VALUE as in the study file (repeatable)");

  std::string get_study, get_key, material_study, material_out;
  CLI::App *g =
      app.add_subcommand("get", "print one value of a study file (lists space-separated)");
  g->add_option("study", get_study, "study file")->required();
  g->add_option("key", get_key,
                "e.g. particles.roughness, stress.mean, samples.packings, wave.direction")
      ->required();
  CLI::App *mat =
      app.add_subcommand("material", "write the material of a study as a LIGGGHTS include");
  mat->add_option("study", material_study, "study file")->required();
  mat->add_option("--out", material_out, "include file")->required();

  StateOptions so;
  CLI::App *fcc = app.add_subcommand("fcc-state",
                                     "plan one FCC state (include, manifest); prints keep or make");
  CLI::App *rnd = app.add_subcommand(
      "random-stage", "plan one stage of a random path (include, manifest); prints keep or make");
  for (CLI::App *sub : {fcc, rnd}) {
    sub->add_option("--study", so.study, "study file (default: the paper's)");
    sub->add_option("--S_q", so.S_q_text,
                    "RMS roughness of each sphere surface [m] (a value of particles.roughness)");
    sub->add_option("--out", so.out, "prefix of the state")->required();
    sub->add_flag("--replace", so.replace,
                  "remove a finished state made from other inputs and make it again");
  }
  fcc->add_option("--sigma", so.sigma, "isotropic stress [Pa]")->required();
  fcc->add_option("--layers-z", so.layers_z, "(001) layers (default: the study's)")
      ->check(CLI::Range(2, 100000));
  fcc->add_option("--layers-xy", so.layers_xy, "spheres per row (default: the study's)")
      ->check(CLI::Range(2, 10000));
  rnd->add_option("--packing", so.packing, "rdp or rlp")
      ->required()
      ->check(CLI::IsMember({"rdp", "rlp"}));
  rnd->add_option("--stage", so.stage, "stage name: the stress in Pa, or 1e3_frictionless")
      ->required();
  rnd->add_option("--path", so.path, "the stages of the path up to this one (space-separated)");
  rnd->add_option("--previous", so.previous,
                  "prefix of the previous stage's state (none for the first)");
  rnd->add_option("--n", so.n, "spheres (default: the study's)");
  rnd->add_option("--aspect", so.aspect, "cloud length / width (default: the study's)");
  rnd->add_option("--seed", so.seed, "insertion seed (default: the study's)");

  WaveOptions wo;
  CLI::App *w = app.add_subcommand(
      "wave", "plan the manifest of a wave run through a state; prints keep or make");
  w->add_option("--state", wo.state, "prefix of the saved state")->required();
  w->add_option("--out", wo.out, "prefix of the wave run")->required();
  w->add_option("--study", wo.study, "study file for the wave parameters (default: the paper's)");
  w->add_option("--packing", wo.packing, "fcc|random: checked against the state");
  w->add_option("--S_q", wo.S_q, "checked against the state");
  w->add_option("--sigma", wo.sigma, "checked against the state");
  w->add_option("--direction", wo.direction, "x or y (S-wave) or z (P-wave)");
  w->add_option("--dt", wo.dt, "time step: auto (critical step / 4) or s");
  w->add_option("--vtk-dt", wo.vtk_dt, "snapshot interval: auto, s, or 0 for none");
  w->add_option("--pulse", wo.pulse, "cosine or hann");
  w->add_option("--f", wo.f, "pulse frequency [Hz]");
  w->add_option("--A", wo.A, "half the double amplitude [m]");
  w->add_option("--cycles", wo.cycles, "periods under the Hann window");
  w->add_option("--mu", wo.mu, "friction during the wave");
  w->add_option("--reseat-max-time", wo.reseat_max,
                "damped relaxation on the new mesh walls [s], the longest with --reseat-quiet (0: none; default 2e-3 for random states, 0 for FCC)");
  w->add_option("--reseat-quiet", wo.reseat_quiet,
                "end the relaxation once the kinetic energy is below this fraction of the pulse's work (default 0: the whole time)");
  w->add_option("--reseat-step", wo.reseat_step,
                "step of the relaxation: half_critical (half the critical step, at most tau / 20; default), wave (the wave's own step, at most tau / 20, at least half the critical step) or damping (tau / 40, at most a third of the critical step: the waves before the fifteenth session); default: the study's wave.reseat_step");
  w->add_option("--reseat-damping-time", wo.reseat_tau,
                "damping time constant tau of the relaxation [s] (default: the study's wave.reseat_damping_time, 2e-5)");
  w->add_option("--reseat-relax-time", wo.relax_time,
                "a first, milder damping that relaxes the slow modes before it [s] (default: the study's wave.reseat_relax_time, 0: none)");
  w->add_option("--reseat-relax-transits", wo.relax_transits,
                "the relaxation's length in transits L / V of the state's analytic V, instead of --reseat-relax-time (default: the study's wave.reseat_relax_transits, 0: none)");
  w->add_option("--reseat-relax-damping-time", wo.relax_tau,
                "its damping time constant [s] (default: the study's wave.reseat_relax_damping_time, 1e-4)");
  w->add_option("--energy-dt", wo.energy_dt, "energy record interval [s] (0: none)");
  w->add_flag("--replace", wo.replace,
              "remove a finished run made from other inputs and make it again");

  std::string finish_prefix;
  CLI::App *fin =
      app.add_subcommand("finish", "the result is complete: its inputs become its manifest");
  fin->add_option("--result", finish_prefix, "prefix of the state or wave")->required();

  std::string jobs_study, jobs_out, jobs_kind;
  CLI::App *jb = app.add_subcommand(
      "jobs", "the states and waves of a study as shell assignments, one per line");
  jb->add_option("study", jobs_study, "study file")->required();
  jb->add_option("--out", jobs_out, "study folder")->required();
  jb->add_option("--kind", jobs_kind, "wave, run or forces")->required();
  CLI::App *col = app.add_subcommand(
      "collect", "write DIR/results.csv from the study's finished states and waves");
  col->add_option("study", jobs_study, "study file")->required();
  col->add_option("--out", jobs_out, "study folder")->required();

  std::string name_value;
  CLI::App *nm = app.add_subcommand("name", "a number as file names write it (1e5, 5e-7, 0)");
  nm->add_option("value", name_value)->required();

  std::string compare_a, compare_b;
  CLI::App *cmp =
      app.add_subcommand("compare", "the differences of two manifests (exit 1 when they differ)");
  cmp->add_option("old", compare_a)->required();
  cmp->add_option("new", compare_b)->required();

  if (const int status = tool::parse(app, argc, argv); status >= 0) return status;
  try {
    if (*c) return check(co);
    if (*g) return get(get_study, get_key);
    if (*mat) return material(material_study, material_out);
    if (*fcc) return fcc_state(so);
    if (*rnd) return random_stage(so);
    if (*w) return plan_wave(wo);
    if (*fin) return finish(finish_prefix);
    if (*jb) return jobs(jobs_study, jobs_out, jobs_kind);
    if (*col) return collect(jobs_study, jobs_out);
    if (*cmp) return compare(compare_a, compare_b);
    if (*nm) return std::puts(short_number(numbers_of(name_value, "name").at(0)).c_str()), 0;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "study-plan: %s\n", e.what());
    return 2;
  }
  return 2;
}
