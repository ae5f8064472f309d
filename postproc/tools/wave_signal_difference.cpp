// wave-signal-difference: the receiver (and transmitter) stress of one wave run against a reference run
// through the same state, e.g. a coarser time step against the finest (bench/timestep_sweep.sh).
#include <cstdio>
#include <string>

#include "common/cli.h"
#include "wave/run_files.h"
#include "wave/signal_difference.h"

namespace {

const char *usage =
    "usage: wave-signal-difference --reference PREFIX --run PREFIX\n"
    "  Reads PREFIX.wave.txt and PREFIX.walls.txt of both runs and prints, for the receiver and the\n"
    "  transmitter stress, the RMS and the largest difference relative to the reference's peak, over the\n"
    "  time both records cover. Last line: receiver_rms receiver_max (fractions).\n";

int run(const cli::Args &a) {
  const wave::RunInfo ref_info = wave::read_info(a.text("reference")), run_info = wave::read_info(a.text("run"));
  if (ref_info.direction != run_info.direction)
    throw std::runtime_error("the runs move their transmitters along different axes (" + ref_info.direction + ", " + run_info.direction + ")");
  const wave::WallSignals ref = wave::read_walls(ref_info), other = wave::read_walls(run_info);
  const wave::SignalDifference r = wave::signal_difference(ref.receiver, other.receiver);
  const wave::SignalDifference t = wave::signal_difference(ref.transmitter, other.transmitter);
  std::printf("receiver stress: RMS difference %.4g %%, largest %.4g %% of the reference peak (%zu records to t = %.6g s)\n",
              100 * r.rms, 100 * r.max, r.points, r.t_end);
  std::printf("transmitter stress: RMS difference %.4g %%, largest %.4g %% of the reference peak\n", 100 * t.rms, 100 * t.max);
  std::printf("%.6g %.6g\n", r.rms, r.max);
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  return cli::run_tool(argc, argv, "wave-signal-difference", usage, {"reference", "run"}, {}, run);
}
