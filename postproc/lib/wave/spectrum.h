// Spectra of the wall signals with FFTW (Fig. 7): amplitude spectra, the gain factor |R(f)| /
// |T(f)|, the cut-off frequency, and cross-correlation by FFT.
#ifndef LIGGGHTS_ROUGH_WAVE_SPECTRUM_H
#define LIGGGHTS_ROUGH_WAVE_SPECTRUM_H

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <vector>

namespace wave {

inline std::size_t next_power_of_two(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

// Discrete Fourier transform of a real signal zero-padded to n: X_k = sum_j y_j exp(-2 pi i j k /
// n).
inline std::vector<std::complex<double>> real_fft(const std::vector<double> &y, std::size_t n) {
  if (n < y.size()) throw std::invalid_argument("real_fft: padding shorter than the signal");
  double *in = fftw_alloc_real(n);
  fftw_complex *out = fftw_alloc_complex(n / 2 + 1);
  fftw_plan plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), in, out, FFTW_ESTIMATE);
  for (std::size_t j = 0; j < n; ++j) in[j] = j < y.size() ? y[j] : 0.0;
  fftw_execute(plan);
  std::vector<std::complex<double>> X(n / 2 + 1);
  for (std::size_t k = 0; k < X.size(); ++k) X[k] = {out[k][0], out[k][1]};
  fftw_destroy_plan(plan);
  fftw_free(in);
  fftw_free(out);
  return X;
}

// c[k] = sum_i a[i] b[i + k], k = 0 .. n-1 (b lags a by k samples), by FFT with zero padding.
inline std::vector<double> correlate(const std::vector<double> &a, const std::vector<double> &b) {
  const std::size_t n = a.size();
  if (b.size() != n || n == 0)
    throw std::invalid_argument("correlate: signals of equal, non-zero length needed");
  const std::size_t m = next_power_of_two(2 * n);
  const auto A = real_fft(a, m), B = real_fft(b, m);
  fftw_complex *in = fftw_alloc_complex(m / 2 + 1);
  double *out = fftw_alloc_real(m);
  fftw_plan plan = fftw_plan_dft_c2r_1d(static_cast<int>(m), in, out, FFTW_ESTIMATE);
  for (std::size_t k = 0; k < A.size(); ++k) {
    const std::complex<double> p = std::conj(A[k]) * B[k];
    in[k][0] = p.real();
    in[k][1] = p.imag();
  }
  fftw_execute(plan);
  std::vector<double> c(n);
  for (std::size_t k = 0; k < n; ++k) c[k] = out[k] / static_cast<double>(m);
  fftw_destroy_plan(plan);
  fftw_free(in);
  fftw_free(out);
  return c;
}

// The samples of s up to t_cut (zero after), the last `taper` fraction of [0, t_cut] under a cosine
// taper.
template <class SeriesT>
std::vector<double> windowed(const SeriesT &s, double t_cut, double taper) {
  std::vector<double> y(s.y.size(), 0.0);
  const double t0 = s.t.front(), t_taper = t_cut - taper * (t_cut - t0);
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (s.t[i] > t_cut) break;
    const double w = s.t[i] <= t_taper
                         ? 1.0
                         : 0.5 * (1.0 + std::cos(M_PI * (s.t[i] - t_taper) / (t_cut - t_taper)));
    y[i] = w * s.y[i];
  }
  return y;
}

struct Spectrum {
  std::vector<double> f, amplitude;  // [Hz], |X(f)| dt (continuous-transform scale) [unit s]
};

inline Spectrum amplitude_spectrum(const std::vector<double> &y, double dt, std::size_t pad_to) {
  const std::size_t n = next_power_of_two(std::max(pad_to, y.size()));
  const auto X = real_fft(y, n);
  Spectrum s;
  for (std::size_t k = 0; k < X.size(); ++k) {
    s.f.push_back(k / (n * dt));
    s.amplitude.push_back(std::abs(X[k]) * dt);
  }
  return s;
}

// Gain factor and cut-off frequency (README, "Cut-off frequency"): the gain is computed where the
// transmitted amplitude is at least `band` of its maximum; the pass-band level is the median gain
// over [0.25 f0, 0.75 f0]; the cut-off is the lowest frequency above 0.5 f0 where the gain falls
// below `threshold` times the pass-band level. Not resolved when that never happens inside the
// band.
// The status a cut-off record (wave-spectrum's PREFIX.cutoff.csv) starts with when the wave has no
// P-P transit time, so no window and no spectrum: paper-figures names such a wave instead of drawing it.
inline const char *const no_transit_status = "not resolved: no P-P transit time";
// ... or when the record ends inside the receiver's window (a wave slower than planned)
inline const char *const short_record_status = "not resolved: record too short";
inline bool has_no_spectrum(const std::string &cutoff_status) {
  return cutoff_status.rfind(no_transit_status, 0) == 0 ||
         cutoff_status.rfind(short_record_status, 0) == 0;
}

struct Gain {
  std::vector<double> f,
      gain;  // gain < 0 where not computed (transmitted amplitude below the band)
  double pass_band = 0, cutoff = 0, f_band_end = 0;
  bool resolved = false;
  std::string why;
};

inline Gain gain_factor(const Spectrum &T, const Spectrum &R, double f0, double band = 0.01,
                        double threshold = 0.1) {
  Gain g;
  double Tmax = 0;
  for (double a : T.amplitude) Tmax = std::fmax(Tmax, a);
  if (!(Tmax > 0)) throw std::runtime_error("gain: the transmitted signal is zero");
  std::vector<double> pass;
  for (std::size_t k = 0; k < T.f.size(); ++k) {
    const bool in_band = T.amplitude[k] >= band * Tmax;
    g.f.push_back(T.f[k]);
    g.gain.push_back(in_band ? R.amplitude[k] / T.amplitude[k] : -1.0);
    if (in_band) g.f_band_end = T.f[k];
    if (in_band && T.f[k] >= 0.25 * f0 && T.f[k] <= 0.75 * f0) pass.push_back(g.gain.back());
  }
  if (pass.empty()) {
    g.why = "no spectral line in [0.25 f0, 0.75 f0] (record too short)";
    return g;
  }
  std::sort(pass.begin(), pass.end());
  g.pass_band = pass[pass.size() / 2];
  for (std::size_t k = 0; k < g.f.size(); ++k) {
    if (g.f[k] < 0.5 * f0 || g.gain[k] < 0) continue;
    if (g.gain[k] < threshold * g.pass_band) {
      // linear interpolation between the last line above and this one
      const double f1 = g.f[k - 1], g1 = g.gain[k - 1] >= 0 ? g.gain[k - 1] : g.gain[k];
      const double level = threshold * g.pass_band;
      g.cutoff = g1 > g.gain[k] ? f1 + (g.f[k] - f1) * (g1 - level) / (g1 - g.gain[k]) : g.f[k];
      g.resolved = true;
      return g;
    }
  }
  g.why = "the gain stays above " + std::to_string(threshold) + " of its pass-band level up to " +
          std::to_string(g.f_band_end) + " Hz, the end of the transmitted band";
  return g;
}

}  // namespace wave

#endif
