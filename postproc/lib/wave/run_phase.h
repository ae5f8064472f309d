// The phase velocity of one wave run (wave/phase_velocity.h applied to its line traces): heights from
// the transmitter wall, spheres from 2 D up, and the window bounded by the run's own V_S,P-P (else its
// V_S,dL/dt) from PREFIX.velocity.csv. Shared by wave-phase and wave-sweep.
#ifndef LIGGGHTS_ROUGH_WAVE_RUN_PHASE_H
#define LIGGGHTS_ROUGH_WAVE_RUN_PHASE_H

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/csv_reader.h"
#include "wave/phase_velocity.h"
#include "wave/run_files.h"

namespace wave {

inline PhaseVelocity run_phase_velocity(const RunInfo &info, double f) {
  const csv::Table velocity(info.prefix + ".velocity.csv");
  double V_estimate = NAN;
  for (const char *method : {"dl-dt", "p-p"})  // the last with an answer wins: P-P first
    for (std::size_t r = 0; r < velocity.rows(); ++r)
      if (velocity.text(r, "method") == method && velocity.text(r, "status") == "ok")
        V_estimate = velocity.number(r, "V_m_per_s");
  if (!(V_estimate > 0))
    throw std::runtime_error(info.prefix +
                             ".velocity.csv: no V_S,P-P or V_S,dL/dt to bound the window");
  const LineTraces line = read_line(info);
  std::vector<double> z;
  for (double zi : line.z) z.push_back(zi - info.z_bottom);
  return phase_velocity(line.t, z, line.u, f, info.length(), V_estimate, info.T_pulse, 2 * info.D);
}

}  // namespace wave

#endif
