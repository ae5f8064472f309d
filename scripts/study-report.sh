#!/usr/bin/env bash
# Writes DIR/report.md for a finished study (scripts/study.sh): the tables and figures in one Markdown
# file. The study is DIR/study.toml; the wave records listed are the study's own (study-plan jobs).
#   scripts/study-report.sh DIR
set -euo pipefail
source "$(dirname "$0")/lib.sh"
dir=${1:?usage: study-report.sh DIR}
effective=$dir/study.toml
get() { "$BUILD/study-plan" get "$effective" "$1"; }
{
  echo "# liggghts-rough study report"
  echo
  echo "Generated $(date -u +%Y-%m-%dT%H:%MZ) by scripts/study.sh from study.toml: packings $(get samples.packings);"
  echo "S_q = $(get particles.roughness) m; sigma' = $(get stress.mean) Pa (the mean stress p');"
  echo "sigma_x / sigma_z, sigma_y / sigma_z = $(get stress.ratios) (stress.ratios; a random path's 1 kPa start is isotropic)."
  echo "Wave: $(get wave.kind)-wave, pulse $(get wave.pulse), f = $(get wave.frequency) Hz, 2A = $(get wave.double_amplitude) m;"
  echo "mu = $(get friction.wave) during the wave; no damping. Time step $(get wave.time_step)"
  echo "(auto: this fraction of each state's critical step: $(get wave.critical_fraction))."
  echo "Simulated time: the pulse twice and two transits at this fraction of the analytic V: $(get wave.speed_bound)."
  shared=$(get samples.shared_start)
  if [ "$shared" != false ]; then
    echo "Shared between roughnesses (samples.shared_start = $shared): the cloud of each random packing that shares"
    echo "its start, and its compression to 1 kPa (RDP: frictionless; RLP: mu = $(get friction.preparation)), are made once, with the law of"
    echo "the roughness that makes it (true: the first roughness; a list: its first); the paths that share it (true: every"
    echo "other roughness; a roughness: those listed after it in particles.roughness; a list: the others in it) start from that"
    if [ "$(get samples.shared_start_remade)" = true ]; then
      echo "state, make their 1 kPa state with their own law and mu = $(get friction.preparation), and are their own from there; any other"
    else
      echo "state and are compressed from it with their own law and mu = $(get friction.preparation) straight to the first stress"
      echo "(samples.shared_start_remade = false: no 1 kPa state of their own), and are their own from there; any other"
    fi
    echo "path makes its own start (README, shared start)."
  fi
  reseat=$(get wave.reseat_time)   # empty without random packings (the lattice is not re-seated)
  if [ -n "$reseat" ]; then
    echo "Re-seating of the random states on the wave's mesh walls before the pulse: $reseat s of viscous"
    echo "damping with a time constant of $(get wave.reseat_damping_time) s (wave.reseat_time, wave.reseat_damping_time)."
    relax=$(get wave.reseat_relax_time); transits=$(get wave.reseat_relax_transits)   # empty: none
    length=${relax:+$relax s}
    [ -n "$transits" ] && length="${length:+$length; }$transits transits L / V of each state's analytic V"
    if [ -n "$length" ]; then
      echo "Before it, the slow modes' relaxation: $length at a milder damping time constant of"
      echo "$(get wave.reseat_relax_damping_time) s (wave.reseat_relax_time or wave.reseat_relax_transits, wave.reseat_relax_damping_time)."
    fi
  fi
  echo "Picking rules and the analytical model: README.md (Picking rules) and docs/wave_analytic.md."
  echo
  echo "## The paper's conclusions, held against this study"
  echo
  echo "Criteria: postproc/tools/study_conclusions.cpp (the thresholds are stated there)."
  echo
  cat "$dir/conclusions.md"
  echo
  cat "$dir/figures.md"
  echo
  echo "## States (paper Tables 1-2): e, C_N, C_N without rattlers, 12-contact fraction"
  echo
  cat "$dir/states.md"
  echo
  echo "## V_S, G0, n and cut-off frequency against sigma' and S_q (paper Tables 1-2, Fig. 8)"
  echo
  cat "$dir/g0.md"
  echo
  echo "Power-law fits G0 = a sigma'^n per packing and roughness (DEM and analytical):"
  echo
  cat "$dir/g0.fits.md"
  echo
  echo "![G0 against sigma'](g0.png)"
  echo
  echo "## Contact normal forces at the lowest stress, smooth states (paper Fig. 9)"
  echo
  echo '```'
  cat "$dir/forces.txt"
  echo '```'
  echo
  if [ -f "$dir/forces.png" ]; then echo "![force distribution](forces.png)"; fi
  echo
  if [ -f "$dir/sweep.md" ]; then
    echo "## Frequency sweep (wave.frequency): V_S and the gain factor against the pulse frequency"
    echo
    echo "Every state is also run at each frequency of the sweep (waves named ..._f<f>); the phase velocity"
    echo "is that of the driving frequency from the line traces, and for the lattice the chain's dispersion"
    echo "relation gives its phase and group velocity (docs/wave_analytic.md, Dispersion)."
    echo
    cat "$dir/sweep.md"
    echo
    echo "![V against f](sweep.png) ![gain factor](sweep_gain.png)"
    echo
  fi
  if [ -f "$dir/directions.md" ]; then
    echo "## Waves along z of every kind (wave.kind): V_S polarised in x and in y, V_P"
    echo
    echo "Every state is also run with the study's other wave kinds (waves named ..._S_y, ..._P). Under"
    echo "stress.ratios the principal stresses differ; the S-waves' velocities give V_S's stress exponents."
    echo
    cat "$dir/directions.md"
    echo
  fi
  echo "## Wave records"
  echo
  while IFS= read -r -u 3 job; do
    eval "$job"   # packing, S_q, sigma, state, wave
    w=$(basename "$wave")
    echo "### $w"
    echo
    images=()
    for figure in stresses:signals line:line spectrum:spectrum space-time:spacetime; do
      [ -f "$wave.${figure#*:}.png" ] && images+=("![${figure%%:*}](waves/$w.${figure#*:}.png)")
    done
    if [ ${#images[@]} -gt 0 ]; then
      echo "${images[*]:0:3}"; echo
      if [ ${#images[@]} -gt 3 ]; then echo "${images[*]:3}"; echo; fi
    else
      echo "(figures of this wave not in this folder's records: see results.csv)"; echo
    fi
    if [ -f "$wave.snapshots.png" ]; then echo "![wavefront](waves/$w.snapshots.png)"; echo; fi
    if [ -f "$wave.pvd" ]; then echo "ParaView: \`scripts/paraview.sh waves/$w\` (from this folder) opens it with the wavefront in view."; echo; fi
  done 3< <("$BUILD/study-plan" jobs "$effective" --out "$dir" --kind wave)
} > "$dir/report.md"
