// Where a tool's material comes from: the manifest of the state it reads (what the state was made
// from), or a study file (default: the paper's, LIGGGHTS_ROUGH_DEFAULT_STUDY) with one S_q.
#ifndef LIGGGHTS_ROUGH_STUDY_MATERIAL_SOURCE_H
#define LIGGGHTS_ROUGH_STUDY_MATERIAL_SOURCE_H

#include <string>

#include "material.h"
#include "study/manifest.h"
#include "study/study_file.h"

namespace study {

inline const char *paper_study() {
  return LIGGGHTS_ROUGH_DEFAULT_STUDY;
}

inline rough::Material material_of_state(const std::string &prefix) {
  return read_material(read_manifest(prefix), prefix + ".manifest.toml");
}

// A study's material for particles of roughness S_q (walls as the study says).
inline rough::Material material_of_study(const std::string &path, double S_q) {
  return read_study(path).material_for(S_q);
}

// A flag that repeats what the state knows must agree with it.
inline void agree(const std::string &flag, double given, double known, const std::string &source) {
  if (given != known)
    throw Error(flag + " " + readable(given) + " differs from " + readable(known) +
                " recorded in " + source + "; omit " + flag);
}

}  // namespace study

#endif
