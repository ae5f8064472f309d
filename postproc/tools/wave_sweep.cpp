// wave-sweep: a study's frequency sweep (wave.frequency = [f1, f2, ...]) in one table and two
// figures. For every state and frequency: V_S,P-P, V_S,dL/dt and V_S,xcorr of the wave (its
// velocity.csv), its phase velocity at the driving frequency from the line traces
// (wave/phase_velocity.h) and, for the FCC lattice, the phase and group velocity that the layer
// chain's dispersion relation predicts (wave/analytic.h, docs/wave_analytic.md "Dispersion").
// Writes OUT.csv, OUT.md, OUT.png (V against f, a panel per packing) and OUT_gain.png (the gain
// factor of every frequency's wave at the lowest stress, a panel per packing and S_q). Every wave
// of the sweep must be finished (a manifest); a missing one is an error naming it. A study of one
// frequency has no sweep: earlier sweep outputs under OUT are removed and nothing is written.
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "common/csv_reader.h"
#include "common/plot.h"
#include "common/tool.h"
#include "study/jobs.h"
#include "study/manifest.h"
#include "wave/analytic.h"
#include "wave/run_phase.h"
#include "wave/velocity_record.h"

using wave::cell;
using wave::velocity_of;

int main(int argc, char **argv) {
  CLI::App app{"wave-sweep: V_S and the gain factor of a study's frequency sweep"};
  app.name("wave-sweep");
  std::string study_path, dir, out;
  bool no_plot = false;
  app.add_option("--study", study_path, "the study (DIR/study.toml)")->required();
  app.add_option("--dir", dir, "the study folder")->required();
  app.add_option("--out", out, "prefix of the table and figures (default DIR/sweep)");
  app.add_flag("--no-plot", no_plot, "tables only");
  return tool::run(app, argc, argv, [&] {
    const study::Study s = study::read_study(study_path);
    if (out.empty()) out = dir + "/sweep";
    // outputs of an earlier sweep in this folder are not this study's any more
    for (const char *tail : {".csv", ".md", ".png", "_gain.png"}) std::remove((out + tail).c_str());
    if (s.frequencies.size() < 2) {
      std::printf("wave-sweep: %s has one frequency, no sweep\n", study_path.c_str());
      return 0;
    }
    FILE *f = std::fopen((out + ".csv").c_str(), "w");
    FILE *md = std::fopen((out + ".md").c_str(), "w");
    if (!f || !md) throw std::runtime_error("cannot write " + out + ".csv");
    std::fprintf(f, "packing,S_q,sigma,f_Hz,V_pp,V_dl,V_xc,V_phase,V_phase_chain,V_group_chain,"
                    "phase_vs_chain\n");
    std::fprintf(md, "| packing | S_q [um] | sigma' [MPa] | f [kHz] | V_S,P-P | V_S,dL/dt | V_S,xc | "
                     "phase velocity | chain: phase | chain: group | phase / chain |\n"
                     "|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::map<std::string, std::string> v_panels, gain_panels;
    std::map<std::string, int> styles;
    for (const study::Job &j : study::jobs_of(s, dir)) {
      const wave::Material m = s.material_for(j.S_q_m);
      const bool lattice = j.packing == "fcc";
      const wave::FccChain chain =
          lattice ? wave::fcc_chain(m, j.sigma_Pa, s.fcc_layers[2], s.fcc_layers[0], s.ratios,
                                    s.direction() == "y" ? 'y' : 'x')
                  : wave::FccChain{};
      for (const auto &[freq, wave_prefix] : j.sweep) {
        study::read_manifest(wave_prefix);  // finished, or an error naming it
        const csv::Table velocity(wave_prefix + ".velocity.csv");
        const double pp = velocity_of(velocity, "p-p"), dl = velocity_of(velocity, "dl-dt"),
                     xc = velocity_of(velocity, "xcorr");
        const wave::PhaseVelocity ph = wave::run_phase_velocity(wave::read_info(wave_prefix), freq);
        wave::Dispersion d;
        if (lattice) d = wave::fcc_dispersion(chain, s.direction() != "z", freq);
        std::fprintf(f, "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", j.packing.c_str(), j.S_q.c_str(),
                     j.sigma.c_str(), cell(freq).c_str(), cell(pp).c_str(), cell(dl).c_str(),
                     cell(xc).c_str(), cell(ph.V).c_str(), cell(d.phase).c_str(),
                     cell(d.group).c_str(), cell(ph.V / d.phase, "%.6f").c_str());
        std::fprintf(md, "| %s | %.2g | %.3g | %.4g | %s | %s | %s | %s | %s | %s | %s |\n",
                     j.packing.c_str(), 1e6 * j.S_q_m, 1e-6 * j.sigma_Pa, 1e-3 * freq,
                     cell(pp, "%.1f").c_str(), cell(dl, "%.1f").c_str(), cell(xc, "%.1f").c_str(),
                     cell(ph.V, "%.1f").c_str(), cell(d.phase, "%.1f").c_str(),
                     cell(d.group, "%.1f").c_str(), cell(ph.V / d.phase, "%.4f").c_str());
        if (j.sigma_Pa == s.stresses.front()) {
          std::string &panel = gain_panels[j.packing + " S_q = " + j.S_q + " m"];
          panel += std::string(panel.empty() ? "plot " : ", ") +
                   plot::quoted(wave_prefix + ".spectrum.csv") +
                   " using 1:4 with lines lw 2 title 'f = " + cell(1e-3 * freq) + " kHz'";
        }
      }
      // V against f: this state's rows of OUT.csv (x: f in kHz)
      const std::string pick = "(strcol(1) eq '" + j.packing + "' && strcol(2) eq '" + j.S_q +
                               "' && strcol(3) eq '" + j.sigma + "' ? $";
      std::string &panel = v_panels[j.packing];
      const std::string lc = " lc " + std::to_string(++styles[j.packing]);
      const std::string label = "S_q " + j.S_q + " m, " + j.sigma + " Pa";
      panel += std::string(panel.empty() ? "plot " : ", ") + plot::quoted(out + ".csv") +
               " using ($4/1e3):" + pick + "8 : NaN) with points pt 7" + lc + " title '" + label +
               ": phase velocity', '' using ($4/1e3):" + pick + "5 : NaN) with points pt 4" + lc +
               " title 'V_{S,P-P}'";
      if (lattice)
        panel += ", '' using ($4/1e3):" + pick + "9 : NaN) with lines lw 2" + lc +
                 " title 'chain: phase', '' using ($4/1e3):" + pick + "10 : NaN) with lines dt 2" +
                 lc + " title 'chain: group'";
    }
    std::fclose(f);
    std::fclose(md);
    if (!no_plot) {
      std::string plots = "set multiplot layout 1," + std::to_string(v_panels.size()) +
                          " title 'V_S against the pulse frequency'\n";
      for (const auto &[packing, panel] : v_panels)
        plots += "set title '" + packing + "'\n" + panel + "\n";
      plot::png(out + ".png",
                "set xlabel 'f [kHz]'\nset ylabel 'V [m/s]'\nset key bottom left font ',8'\n" +
                    plots + "unset multiplot",
                100 + 600 * static_cast<int>(v_panels.size()), 600);
      std::string gains = "set multiplot layout 1," + std::to_string(gain_panels.size()) +
                          " title 'gain factor at the lowest stress, each pulse frequency'\n";
      for (const auto &[label, panel] : gain_panels)
        gains += "set title '" + label + "'\n" + panel + "\n";
      plot::png(out + "_gain.png",
                "set xlabel 'f [kHz]'\nset ylabel 'gain |R|/|T|'\nset xrange [0:*]\nset key top "
                "right font ',8'\n" +
                    gains + "unset multiplot",
                100 + 500 * static_cast<int>(gain_panels.size()), 500);
    }
    std::printf("wave-sweep: %zu frequencies: %s.csv, %s.md%s\n", s.frequencies.size(),
                out.c_str(), out.c_str(), no_plot ? "" : (", " + out + ".png").c_str());
    return 0;
  });
}
