// How long a wave run must be: the pulse, two transits at a lower bound of the wave speed (the
// spectra need the receiver up to its first peak plus one more transit, wave-spectrum), and one
// more pulse length. The lower bound is a fraction of wave-plan's analytic V (wave.speed_bound):
// the analytic V of a lattice is slowed a few per cent by dispersion (0.85 V); the DEM wave of a
// random packing is slower than the homogeneous analytic model (paper: the model overestimates;
// 0.5 V by default). Measured V_S,P-P / V over 503 random waves of 18 seeds of the paper-fit preset
// (6-7 D wide, the paper's length and void ratios): RDP 0.80-0.85, RLP 0.70-0.82; their records
// cut at 0.65 V gave the same P-P, dL/dt and cut-off, digit for digit, in 23 % less simulated time
// (docs/paper/fit.md, twenty-fifth session), and studies/paper-fit.toml takes 0.65. The default
// stays 0.5 for V_S,xc, which correlates the whole records: the reflections a longer record holds
// (the transmitter's at two transits with the receiver's at three) carry its normalised peak, and
// at 0.65 V it lost 201 of its 345 answers there. A wave slower than its bound is caught, not
// truncated silently: its receiver window then runs past the record (wave-spectrum: record too
// short).
#ifndef LIGGGHTS_ROUGH_WAVE_PLAN_H
#define LIGGGHTS_ROUGH_WAVE_PLAN_H

namespace wave {

constexpr double lattice_speed_bound = 0.85, random_speed_bound = 0.5;  // of the analytic V

inline double default_speed_bound(bool lattice) {
  return lattice ? lattice_speed_bound : random_speed_bound;
}

inline double simulated_time(double pulse_duration, double wall_distance, double V_low) {
  return 2.0 * pulse_duration + 2.0 * wall_distance / V_low;
}

}  // namespace wave

#endif
