// The transmitter wall's input motion, exactly as decks/include/wave_pulse_*.liggghts write it (paper: one
// period of a phase-shifted sine, f = 20 kHz, 2A = 20 nm). Both shapes start and end at rest.
#ifndef LIGGGHTS_ROUGH_WAVE_PULSE_H
#define LIGGGHTS_ROUGH_WAVE_PULSE_H

#include <cmath>
#include <stdexcept>
#include <string>

namespace wave {

struct Pulse {
  std::string shape = "cosine";  // cosine (paper) or hann
  double f = 2e4;                // [Hz]
  double A = 1e-8;               // half the double amplitude [m]
  int cycles = 3;                // periods under the Hann window

  double duration() const { return shape == "hann" ? cycles / f : 1.0 / f; }
  // cosine: X = A (1 - cos(2 pi f t)); hann: X = A sin(2 pi f t) sin^2(pi f t / n); 0 outside [0,
  // T]
  double X(double t) const {
    if (t < 0 || t > duration()) return 0.0;
    if (shape == "hann") {
      const double w = std::sin(M_PI * f * t / cycles);
      return A * std::sin(2 * M_PI * f * t) * w * w;
    }
    return A * (1.0 - std::cos(2 * M_PI * f * t));
  }
  // the largest |X(t)| (2A for the cosine pulse): the colour range of the wave's pictures
  double peak() const {
    double m = 0;
    for (int k = 0; k <= 4000; ++k) m = std::fmax(m, std::fabs(X(duration() * k / 4000)));
    return m;
  }
  void check() const {
    if (shape != "cosine" && shape != "hann")
      throw std::invalid_argument("pulse: unknown shape '" + shape + "' (cosine or hann)");
    if (!(f > 0) || !std::isfinite(f))
      throw std::invalid_argument("pulse: frequency f must be > 0 Hz");
    if (!(A > 0) || !std::isfinite(A))
      throw std::invalid_argument("pulse: amplitude A must be > 0 m");
    if (cycles < 1) throw std::invalid_argument("pulse: cycles must be >= 1");
  }
};

}  // namespace wave

#endif
