// The names of a study's states and waves, the one place they are made: study-plan hands them to
// the drivers, and the report's tools find the records under the same names.
#ifndef LIGGGHTS_ROUGH_STUDY_JOBS_H
#define LIGGGHTS_ROUGH_STUDY_JOBS_H

#include <string>
#include <utility>
#include <vector>

#include "study/names.h"
#include "study/study_file.h"

namespace study {

struct Job {
  std::string packing, S_q, sigma, state, wave, folder;  // S_q, sigma: short_number text
  std::string start;  // random paths with samples.shared_start: the state the path starts from
  double S_q_m = 0, sigma_Pa = 0;
  // every wave through the state: (f, prefix) for each frequency of the study; the first is `wave`
  std::vector<std::pair<double, std::string>> sweep;
  // the waves of the study's other kinds (wave.kind a list), at the main frequency: (kind, prefix)
  std::vector<std::pair<std::string, std::string>> kinds;
};

// The wave of another kind than the main one: the main wave's name with _<kind> (_S_y, _P, _S).
inline std::string kind_wave(const std::string &wave, const std::string &kind) {
  return wave + "_" + kind;
}

// The wave at frequency f of a sweep: the main wave's name, with _f<f> unless f is the main one.
inline std::string sweep_wave(const std::string &wave, double f, double main_f) {
  return f == main_f ? wave : wave + "_f" + short_number(f);
}

inline std::vector<Job> jobs_of(const Study &s, const std::string &out) {
  std::vector<Job> jobs;
  for (const auto &p : s.packings)
    for (std::size_t k = 0; k < s.roughness.size(); ++k)
      for (double sigma : s.stresses) {
        const double q = s.roughness[k];
        Job j;
        j.packing = p;
        j.S_q = short_number(q);
        j.sigma = short_number(sigma);
        j.S_q_m = q;
        j.sigma_Pa = sigma;
        j.folder = p == "fcc" ? out + "/states/fcc" : out + "/states/" + p + "_Sq" + j.S_q;
        j.state = p == "fcc" ? j.folder + "/fcc_Sq" + j.S_q + "_sigma" + j.sigma
                             : j.folder + "/" + p + "_sigma" + j.sigma;
        j.wave = out + "/waves/" + p + "_Sq" + j.S_q + "_sigma" + j.sigma;
        for (double f : s.frequencies) j.sweep.emplace_back(f, sweep_wave(j.wave, f, s.frequency));
        for (std::size_t k = 1; k < s.wave_kinds.size(); ++k)
          j.kinds.emplace_back(s.wave_kinds[k], kind_wave(j.wave, s.wave_kinds[k]));
        // The shared start: the 1 kPa start of the shared roughness' path (RDP: its frictionless
        // 1 kPa state, RLP: its 1 kPa state), named as scripts/prepare-random.sh names its stages.
        if (const int from = p == "fcc" ? -1 : s.start_roughness_of(p, k); from >= 0)
          j.start = out + "/states/" + p + "_Sq" + short_number(s.roughness[from]) + "/" + p +
                    "_sigma" + (p == "rdp" ? "1e3_frictionless" : "1e3");
        jobs.push_back(j);
      }
  return jobs;
}

}  // namespace study

#endif
