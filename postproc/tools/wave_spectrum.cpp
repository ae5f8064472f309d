// wave-spectrum: amplitude spectra of the transmitter and receiver wall stresses, the gain factor
// |R(f)| / |T(f)| (paper Fig. 7) and the cut-off frequency, the highest frequency transmitted
// (wave/spectrum.h and README "Cut-off frequency": the gain falls below 0.1 of its pass-band
// level). Writes PREFIX.spectrum.csv, PREFIX.spectrum.png and PREFIX.cutoff.csv; exit 3 when the
// cut-off is not resolved. Without a P-P transit time there is no window and so no spectrum: only
// the cut-off record is written, saying so.
#include <cstdio>
#include <string>

#include "common/tool.h"
#include "common/plot.h"
#include "study/names.h"
#include "wave/picking.h"
#include "wave/run_files.h"
#include "wave/spectrum.h"

namespace {

struct Options {
  std::string run, out;
  double threshold = 0.1, band = 0.01;
  bool no_plot = false;
};

// PREFIX.cutoff.csv: the cut-off and its pass band, or (gain null: no spectrum, the status starting
// with no_spectrum; or not resolved) empty numbers and the reason, why, in the status, which is one
// CSV field (no commas)
void write_cutoff(const std::string &out, const wave::Gain *g, double threshold, std::string why,
                  const char *no_spectrum = wave::no_transit_status) {
  FILE *s = std::fopen((out + ".cutoff.csv").c_str(), "w");
  if (!s) throw std::runtime_error("cannot write " + out + ".cutoff.csv");
  std::fprintf(s, "cutoff_Hz,pass_band_gain,band_end_Hz,threshold,status\n");
  for (char &c : why)
    if (c == ',' || c == '\n') c = ';';
  if (g && g->resolved)
    std::fprintf(s, "%.9g,%.9g,%.9g,%.9g,ok\n", g->cutoff, g->pass_band, g->f_band_end, threshold);
  else if (g)
    std::fprintf(s, ",%.9g,%.9g,%.9g,not resolved: %s\n", g->pass_band, g->f_band_end, threshold,
                 why.c_str());
  else
    std::fprintf(s, ",,,%.9g,%s %s\n", threshold, no_spectrum, why.c_str());
  if (std::fclose(s) != 0) throw std::runtime_error("cannot write " + out + ".cutoff.csv");
}

int run(const Options &o) {
  const std::string prefix = o.run, out = o.out.empty() ? o.run : o.out;
  const double threshold = o.threshold, band = o.band;
  const wave::RunInfo r = wave::read_info(prefix);
  const wave::WallSignals w = wave::read_walls(r);
  // Each signal is cut before the wall sees the next reflection: the transmitter at its first peak
  // plus one transit, the receiver at its first major peak plus one transit (the reflections return
  // after two), with a cosine taper over the last 20 % of each window. The transit is the P-P time.
  const wave::Velocity pp = wave::peak_to_peak(r, w);
  if (!pp.ok) {
    // The cut-off record still says why, so a study collects the wave (without a cut-off) rather
    // than stopping; a spectrum of an earlier run under this name is not this run's and goes.
    for (const char *stale : {".spectrum.csv", ".spectrum.png"}) std::remove((out + stale).c_str());
    write_cutoff(out, nullptr, threshold, "to window the signals (" + pp.why + ")");
    std::printf("cut-off frequency not resolved: no P-P transit time to window the signals (%s)\n",
                pp.why.c_str());
    return 3;
  }
  const double t_T = pp.t_T, t_R = pp.t_R;
  // A record that ends inside the receiver's window was planned for a faster wave than this one
  // (wave-plan: two transits at wave.speed_bound of the analytic V): a truncated window would give
  // a gain, but not this wave's, so there is none.
  const double record_end = w.receiver.t.empty() ? 0 : w.receiver.t.back();
  if (t_R + pp.time > record_end) {
    for (const char *stale : {".spectrum.csv", ".spectrum.png"}) std::remove((out + stale).c_str());
    const std::string why = "(the receiver's window ends at " + study::readable(t_R + pp.time) +
                            " s but the record at " + study::readable(record_end) +
                            " s: the wave is slower than wave.speed_bound of the analytic V; lower it)";
    write_cutoff(out, nullptr, threshold, why, wave::short_record_status);
    std::printf("cut-off frequency %s %s\n", wave::short_record_status, why.c_str());
    return 3;
  }
  const std::vector<double> Ty = wave::windowed(w.transmitter, t_T + pp.time, 0.2),
                            Ry = wave::windowed(w.receiver, t_R + pp.time, 0.2);
  // pad to 8 x the record for a fine frequency grid (the spectra are smooth: no extra information)
  const std::size_t pad = 8 * w.transmitter.y.size();
  const wave::Spectrum T = wave::amplitude_spectrum(Ty, w.record_dt, pad),
                       R = wave::amplitude_spectrum(Ry, w.record_dt, pad);
  const wave::Gain g = wave::gain_factor(T, R, r.f, band, threshold);
  FILE *f = std::fopen((out + ".spectrum.csv").c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + out + ".spectrum.csv");
  std::fprintf(f, "f_kHz,transmitter_Pa_s,receiver_Pa_s,gain\n");
  for (std::size_t k = 0; k < T.f.size() && T.f[k] <= 6 * r.f; ++k) {
    if (g.gain[k] >= 0)
      std::fprintf(f, "%.9g,%.9g,%.9g,%.9g\n", 1e-3 * T.f[k], T.amplitude[k], R.amplitude[k],
                   g.gain[k]);
    else
      std::fprintf(f, "%.9g,%.9g,%.9g,\n", 1e-3 * T.f[k], T.amplitude[k], R.amplitude[k]);
  }
  std::fclose(f);
  write_cutoff(out, &g, threshold, g.why);
  if (!o.no_plot) {
    std::string mark =
        g.resolved ? "set arrow from " + std::to_string(1e-3 * g.cutoff) + ", graph 0 to " +
                         std::to_string(1e-3 * g.cutoff) +
                         ", graph 1 nohead lw 2 dt 2 lc rgb 'red'\nset label 'cut-off' at " +
                         std::to_string(1e-3 * g.cutoff) + ", graph 0.9 offset 0.5,0 tc rgb 'red'\n"
                   : "";
    plot::png(
        out + ".spectrum.png",
        "set multiplot layout 2,1\nset xlabel 'f [kHz]'\nset ylabel '|FFT| [Pa s]'\nset title "
        "'Wall stress spectra'\n"
        "plot " +
            plot::quoted(out + ".spectrum.csv") +
            " using 1:2 with lines lw 2 title 'transmitter', '' using 1:3 with lines lw 2 title "
            "'receiver'\n" +
            mark +
            "set ylabel 'gain factor |R|/|T|'\nset title 'Gain factor (paper Fig. 7)'\nplot " +
            plot::quoted(out + ".spectrum.csv") +
            " using 1:4 with lines lw 2 title 'gain'\nunset multiplot",
        900, 900);
  }
  if (g.resolved) {
    std::printf("cut-off frequency %.4g kHz (gain below %.3g of its pass-band level %.4g)\n",
                1e-3 * g.cutoff, threshold, g.pass_band);
    return 0;
  }
  std::printf("cut-off frequency not resolved: %s\n", g.why.c_str());
  return 3;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "wave-spectrum: gain factor of a wave run and its cut-off frequency: the lowest frequency "
      "above f0/2\n"
      "where the gain falls below THRESHOLD x its median over [0.25 f0, 0.75 f0], searched where "
      "the\n"
      "transmitted amplitude is at least BAND x its maximum. Exit 3 when the cut-off lies beyond "
      "that band."};
  app.name("wave-spectrum");
  Options o;
  app.add_option("--run", o.run, "prefix of the wave run")->required();
  app.add_option("--out", o.out, "output prefix (default: the run's)");
  app.add_option("--threshold", o.threshold, "gain level of the cut-off, relative to the pass band")
      ->check(CLI::Range(1e-6, 1.0));
  app.add_option("--band", o.band, "relative transmitted amplitude where the gain is computed")
      ->check(CLI::Range(1e-9, 1.0));
  app.add_flag("--no-plot", o.no_plot, "no PNG figure");
  return tool::run(app, argc, argv, [&] { return run(o); });
}
