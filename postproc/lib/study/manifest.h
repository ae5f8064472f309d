// Manifests: what a saved state or a wave run was made from (TOML, PREFIX.manifest.toml), and the
// resume rule built on them. A planner writes the inputs of a result it is about to make
// (PREFIX.inputs.toml); the driver renames them to PREFIX.manifest.toml when the result is
// complete. A later run with the same inputs keeps the result; with other inputs it is refused with
// the differences (or, when asked with
// --replace, every file of the old result is removed first), so no file of an older run survives
// beside a newer one and no old answer is returned for new inputs.
#ifndef LIGGGHTS_ROUGH_STUDY_MANIFEST_H
#define LIGGGHTS_ROUGH_STUDY_MANIFEST_H

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "study/names.h"
#include "study/study_file.h"

namespace study {

#ifndef LIGGGHTS_ROUGH_VERSION
#define LIGGGHTS_ROUGH_VERSION "unknown"
#endif

// Keys that describe a result but are no input of it: never compared.
inline bool informational(const std::string &key) {
  return key == "manifest.created" || key == "manifest.made_by" || key == "manifest.study_file" ||
         key.rfind("products.", 0) == 0 ||
         key.rfind("acceptance.", 0) == 0 ||  // derived from the inputs when the result is planned
         key == "state.prefix";
}

// key path -> value text, for comparison and messages (numbers at full precision).
inline void flatten(const toml::table &t, const std::string &prefix,
                    std::map<std::string, std::string> &out) {
  for (const auto &[k, v] : t) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table *sub = v.as_table()) {
      flatten(*sub, key, out);
    } else if (const toml::array *a = v.as_array()) {
      std::string text = "[";
      for (const auto &e : *a) {
        if (text.size() > 1) text += ", ";
        if (const auto d = e.value<double>())
          text += exact_number(*d);
        else if (const auto s = e.value<std::string>())
          text += "\"" + *s + "\"";
      }
      out[key] = text + "]";
    } else if (const auto s = v.value_exact<std::string>()) {
      out[key] = "\"" + *s + "\"";
    } else if (const auto b = v.value_exact<bool>()) {
      out[key] = *b ? "true" : "false";
    } else if (const auto d = v.value<double>()) {
      out[key] = exact_number(*d);
    }
  }
}

// The differences of two manifests, one line each ("key: old -> new"); empty when the inputs are
// equal.
inline std::vector<std::string> differences(const toml::table &old_one,
                                            const toml::table &new_one) {
  std::map<std::string, std::string> a, b;
  flatten(old_one, "", a);
  flatten(new_one, "", b);
  std::vector<std::string> out;
  for (const auto &[k, v] : a) {
    if (informational(k)) continue;
    const auto it = b.find(k);
    if (it == b.end())
      out.push_back(k + ": " + v + " -> (not set)");
    else if (it->second != v)
      out.push_back(k + ": " + v + " -> " + it->second);
  }
  for (const auto &[k, v] : b)
    if (!informational(k) && !a.count(k)) out.push_back(k + ": (not set) -> " + v);
  return out;
}

inline void write_toml(const std::string &path, const toml::table &t, const std::string &comment) {
  const std::string tmp = path + ".part";
  {
    std::ofstream f(tmp);
    if (!f) throw Error("cannot write " + path);
    f << "# " << comment << "\n" << t << "\n";
    if (!f) throw Error("cannot write " + path);
  }
  std::filesystem::rename(tmp, path);
}

inline std::string now_utc() {
  char buffer[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buffer;
}

// The [manifest] table every manifest starts with. project_version is an input: a new version may
// make other numbers from the same inputs.
inline toml::table header(const std::string &kind, const std::string &made_by) {
  return toml::table{{"kind", kind},
                     {"project_version", LIGGGHTS_ROUGH_VERSION},
                     {"made_by", made_by},
                     {"created", now_utc()}};
}

// The spheres' table: diameter and (mean) roughness, and a roughness spread only when there is one
// (so that states made before it existed stay equal to new ones), with the types it became.
inline toml::table particles_table(const rough::Material &m) {
  toml::table t{{"diameter", m.D}, {"roughness", m.S_q}};
  if (m.roughness_spread()) {
    t.insert("roughness_cv", m.roughness_cv);
    t.insert("roughness_accuracy", m.roughness_accuracy);
    toml::array types;
    for (double v : m.roughness_types().S_q) types.push_back(v);
    t.insert("roughness_types", types);
  }
  return t;
}

inline toml::table material_table(const rough::Material &m) {
  return toml::table{{"shear_modulus", m.G_p}, {"poisson_ratio", m.nu_p}, {"density", m.rho_p}};
}
// The paper's law keeps the table it always had (so results made before law.model existed stay
// equal to new ones); the Cavarretta law records its model and delta_2 instead of the coefficients.
// Likewise the tangential form is recorded only when it is not the paper's incremental one.
inline toml::table law_table(const rough::Material &m) {
  toml::table t =
      m.cavarretta
          ? toml::table{{"model", m.normal_model()}, {"cavarretta_delta_2", m.cavarretta_delta_2}}
          : toml::table{{"delta_1_coefficient", m.delta_1_coefficient},
                        {"delta_2_coefficient", m.delta_2_coefficient}};
  if (m.tangential_total) t.insert("tangential_form", m.tangential_form());
  return t;
}

// FNV-1a 64 of a file's bytes: identifies the state a wave started from (the same state made again
// from the same inputs has the same digest; another state of the same name has another).
inline std::string file_digest(const std::string &path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(path + ": cannot open file");
  std::uint64_t h = 1469598103934665603ull;
  char buffer[1 << 16];
  while (f.read(buffer, sizeof buffer) || f.gcount() > 0) {
    for (std::streamsize i = 0; i < f.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buffer[i]);
      h *= 1099511628211ull;
    }
  }
  char text[24];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

// The material a manifest records (a state's, or the state of a wave).
inline rough::Material read_material(const toml::table &t, const std::string &path) {
  rough::Material m;
  const auto need = [&](const char *section, const char *key) {
    const auto v = t[section][key].value<double>();
    if (!v) throw Error(path + ": manifest has no " + std::string(section) + "." + key);
    return *v;
  };
  m.G_p = need("material", "shear_modulus");
  m.nu_p = need("material", "poisson_ratio");
  m.rho_p = need("material", "density");
  m.D = need("particles", "diameter");
  m.S_q = need("particles", "roughness");
  m.S_q_wall = need("walls", "roughness");
  m.roughness_cv = t["particles"]["roughness_cv"].value_or(0.0);
  m.roughness_accuracy =
      t["particles"]["roughness_accuracy"].value_or(rough::Material::default_roughness_accuracy);
  const std::string model = t["law"]["model"].value_or<std::string>("rough");
  if (model == "rough/cavarretta") {
    m.cavarretta = true;
    m.cavarretta_delta_2 = need("law", "cavarretta_delta_2");
  } else if (model == "rough") {
    m.delta_1_coefficient = need("law", "delta_1_coefficient");
    m.delta_2_coefficient = need("law", "delta_2_coefficient");
  } else {
    throw Error(path + ": manifest has law.model '" + model + "', neither rough nor rough/cavarretta");
  }
  const std::string form = t["law"]["tangential_form"].value_or<std::string>("incremental");
  if (form != "incremental" && form != "total")
    throw Error(path + ": manifest has law.tangential_form '" + form +
                "', neither incremental nor total");
  m.tangential_total = form == "total";
  try {
    m.check();
  } catch (const std::invalid_argument &e) {
    throw Error(path + ": " + e.what());
  }
  return m;
}

// The packing and the stress a state's manifest records (both required).
inline std::string state_packing(const toml::table &t, const std::string &path) {
  const std::string p = t["sample"]["packing"].value_or<std::string>("");
  if (p != "fcc" && p != "rdp" && p != "rlp") throw Error(path + ": manifest has no sample.packing fcc, rdp or rlp (got '" + p + "')");
  return p;
}
inline double state_stress(const toml::table &t, const std::string &path) {
  const auto v = t["stress"]["mean"].value<double>();
  if (!v || !(*v > 0 && *v < 1e12)) throw Error(path + ": manifest has no stress.mean in (0, 1e12) Pa");
  return *v;
}

// The shape of a state's stress: stress.ratios (written only for an anisotropic state).
inline packing::StressRatios state_ratios(const toml::table &t, const std::string &path) {
  packing::StressRatios k;
  const toml::array *a = t["stress"]["ratios"].as_array();
  if (!a) return k;
  const auto x = a->size() == 2 ? a->get(0)->value<double>() : std::nullopt;
  const auto y = a->size() == 2 ? a->get(1)->value<double>() : std::nullopt;
  if (!x || !y || !(*x >= 0.2 && *x <= 5) || !(*y >= 0.2 && *y <= 5))
    throw Error(path + ": stress.ratios must be two numbers in [0.2, 5]");
  k.x = *x;
  k.y = *y;
  return k;
}
inline toml::table stress_table(double mean, const packing::StressRatios &k) {
  toml::table t{{"mean", mean}};
  if (!k.isotropic()) t.insert("ratios", toml::array{k.x, k.y});
  return t;
}

inline toml::table read_manifest(const std::string &prefix) {
  const std::string path = prefix + ".manifest.toml";
  if (!std::filesystem::exists(path))
    throw Error(
        path + ": no manifest: " + prefix +
        " is not a finished result of this workflow (made before manifests, or unfinished)");
  return parse_toml(path);
}

// The files of a result: PREFIX.<suffix> for the suffixes the decks and tools write, and VTK
// snapshots PREFIX_<step>.vtu. Nothing else of the folder is touched (a user's PREFIX.txt is not
// ours).
inline const std::set<std::string> &result_suffixes() {
  static const std::set<std::string> s = {
      // states (decks/include/save_state.liggghts, packing-state, the planner)
      "restart", "atoms.dump", "contacts.dump", "walls.txt", "summary.csv", "summary.tmp",
      "forces.csv", "undamped.txt", "strict.csv", "geometry.liggghts", "log", "log.screen",
      "inputs.liggghts", "cloud.liggghts", "inputs.toml", "inputs.toml.part", "manifest.toml", "manifest.toml.part",
      // waves (decks/wave.liggghts, wave-plan, the postprocessors)
      "wave.txt", "line.dump", "plan.liggghts", "critical.csv", "unstable.txt", "wall_bottom.stl",
      "wall_top.stl", "pvd", "pvsm", "snapshots.png", "spacetime.csv", "spacetime.png", "velocity.csv", "arrivals.csv", "signals.csv", "signals.png",
      "line.png", "line_traces.csv", "cutoff.csv", "spectrum.csv", "spectrum.png", "energy.csv",
      "energy.png", "energy.txt", "energy_atoms.dump", "energy_pairs.dump", "energy_walls.dump"};
  return s;
}

inline std::vector<std::filesystem::path> result_files(const std::string &prefix) {
  namespace fs = std::filesystem;
  const fs::path p(prefix);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  const std::string base = p.filename().string();
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  const std::regex snapshot("(_boundingBox)?_[0-9]+\\.vt[ur]");  // LIGGGHTS writes both with custom/vtk
  for (const auto &e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() <= base.size() + 1 || name.compare(0, base.size(), base) != 0) continue;
    const std::string rest = name.substr(base.size());
    if ((rest[0] == '.' && result_suffixes().count(rest.substr(1))) ||
        std::regex_match(rest, snapshot))
      out.push_back(e.path());
  }
  return out;
}

enum class Decision { keep, make };

// The resume rule. `inputs` are what the result would be made from now.
//   finished with the same inputs                 -> keep
//   finished with other inputs                    -> refuse (differences listed), or with replace:
//   remove, make unfinished run of this workflow (inputs only) -> remove its files, make files of
//   the prefix without inputs/manifest   -> refuse (not ours), or with replace: remove, make
inline Decision decide(const std::string &prefix, const toml::table &inputs, bool replace,
                       const std::string &what) {
  const std::string manifest = prefix + ".manifest.toml", unfinished = prefix + ".inputs.toml";
  const auto files = result_files(prefix);
  const auto clear = [&] {
    for (const auto &f : files) std::filesystem::remove_all(f);
  };
  if (std::filesystem::exists(manifest)) {
    const auto diff = differences(parse_toml(manifest), inputs);
    if (diff.empty()) return Decision::keep;
    if (!replace) {
      std::string text = prefix + ": a finished " + what +
                         " made from other inputs is in the way (" + manifest + "):";
      for (const auto &d : diff) text += "\n  " + d;
      throw Error(text +
                  "\nchoose another output, or pass --replace to remove it and make it again");
    }
    clear();
    return Decision::make;
  }
  if (files.empty() || std::filesystem::exists(unfinished) || replace) {
    clear();
    return Decision::make;
  }
  throw Error(prefix + ": " + std::to_string(files.size()) + " file(s) of that name (e.g. " +
              files.front().filename().string() +
              ") were not made by this workflow (no manifest); move them, choose another output, "
              "or pass --replace");
}

}  // namespace study

#endif
