// wave-signal-difference: the receiver (and transmitter) stress of one wave run against a reference
// run through the same state, e.g. a coarser time step against the finest
// (bench/timestep_sweep.sh).
#include <cstdio>
#include <string>

#include "common/tool.h"
#include "wave/run_files.h"
#include "wave/signal_difference.h"

namespace {

struct Options {
  std::string reference, run;
};

int run(const Options &o) {
  const wave::RunInfo ref_info = wave::read_info(o.reference), run_info = wave::read_info(o.run);
  if (ref_info.direction != run_info.direction)
    throw std::runtime_error("the runs move their transmitters along different axes (" +
                             ref_info.direction + ", " + run_info.direction + ")");
  const wave::WallSignals ref = wave::read_walls(ref_info), other = wave::read_walls(run_info);
  const wave::SignalDifference r = wave::signal_difference(ref.receiver, other.receiver);
  const wave::SignalDifference t = wave::signal_difference(ref.transmitter, other.transmitter);
  std::printf(
      "receiver stress: RMS difference %.4g %%, largest %.4g %% of the reference peak (%zu records "
      "to t = %.6g s)\n",
      100 * r.rms, 100 * r.max, r.points, r.t_end);
  std::printf("transmitter stress: RMS difference %.4g %%, largest %.4g %% of the reference peak\n",
              100 * t.rms, 100 * t.max);
  std::printf("%.6g %.6g\n", r.rms, r.max);
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "wave-signal-difference: for the receiver and the transmitter stress of two runs "
      "(PREFIX.wave.txt,\n"
      ".walls.txt), the RMS and the largest difference relative to the reference's peak, over the "
      "time both\n"
      "records cover. Last line: receiver_rms receiver_max (fractions)."};
  app.name("wave-signal-difference");
  Options o;
  app.add_option("--reference", o.reference, "prefix of the reference run")->required();
  app.add_option("--run", o.run, "prefix of the run")->required();
  return tool::run(app, argc, argv, [&] { return run(o); });
}
