// How long a wave run must be: the pulse, two transits at a lower bound of the wave speed (the
// spectra need the receiver up to its first peak plus one more transit, wave-spectrum), and one
// more pulse length. The analytic V of a lattice is slowed a few per cent by dispersion (bound 0.85
// V); the DEM wave of a random packing is slower than the homogeneous analytic model (bound 0.5 V;
// paper: the model overestimates).
#ifndef LIGGGHTS_ROUGH_WAVE_PLAN_H
#define LIGGGHTS_ROUGH_WAVE_PLAN_H

namespace wave {

inline double lower_speed_bound(double V_analytic, bool lattice) {
  return (lattice ? 0.85 : 0.5) * V_analytic;
}

inline double simulated_time(double pulse_duration, double wall_distance, double V_low) {
  return 2.0 * pulse_duration + 2.0 * wall_distance / V_low;
}

}  // namespace wave

#endif
