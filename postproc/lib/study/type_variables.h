// The atom types of the preparation and wave decks, as the variables of their include files: spheres
// of types 1..n (n roughness types of equal shares, contact_models/roughness_types.h; n = 1 without a
// spread) and walls of type n + 1, with the per-type lists that decks/include/material.liggghts hands
// to LIGGGHTS' property/global fixes. One list per property, so one material stays one material.
#ifndef LIGGGHTS_ROUGH_STUDY_TYPE_VARIABLES_H
#define LIGGGHTS_ROUGH_STUDY_TYPE_VARIABLES_H

#include <string>

#include "material.h"
#include "study/names.h"
#include "study/study_file.h"

namespace study {

// `seed`: the first prime above it seeds the first pass of the decks' type assignment
// (decks/include/roughness_types.liggghts), each further pass the next prime.
inline std::string type_variables(const rough::Material &m, double mu, long seed) {
  const rough::RoughnessTypes types = m.roughness_types();
  const std::size_t n = types.S_q.size(), all = n + 1;
  std::string text = "# --- atom types: spheres 1-" + std::to_string(n) +
                     " (roughness types, equal shares), walls " + std::to_string(all) + "\n";
  const auto var = [&](const std::string &name, const std::string &value, const std::string &comment) {
    std::string padded = name;
    while (padded.size() < 20) padded += ' ';
    text += "variable " + padded + " index " + value + "   # " + comment + "\n";
  };
  const auto list = [&](const std::vector<double> &v) {
    std::string s = "\"";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + exact_number(v[i]);
    return s + "\"";
  };
  var("roughness_types", std::to_string(n), "sphere types");
  var("n_types", std::to_string(all), "atom types: sphere types and the walls'");
  var("wall_type", std::to_string(all), "atom type of the walls");
  std::vector<double> S_q = types.S_q;
  S_q.push_back(m.S_q_wall);
  var("S_q_types", list(S_q), "RMS roughness of each type [m]");
  var("E_p_types", list(std::vector<double>(all, m.E_p())), "Young's modulus of each type [Pa]");
  var("nu_p_types", list(std::vector<double>(all, m.nu_p)), "Poisson's ratio of each type [-]");
  var("mu_pairs", list(std::vector<double>(all * all, mu)), "friction of each pair of types [-]");
  if (n > 1) {
    std::string seeds;
    long p = seed;
    for (std::size_t k = 1; k < n; ++k) {
      do ++p; while (!is_prime(p));
      seeds += (seeds.empty() ? "" : " ") + std::to_string(p);
    }
    var("type_seed", seeds, "seeds of the type assignment's passes (primes)");
  }
  return text;
}

}  // namespace study

#endif
