#!/usr/bin/env bash
# Opens a wave run in ParaView with the project's view of it: paraview-state writes PREFIX.pvsm for that
# run (spheres at their radius coloured by the displacement along the pulse, a symmetric range fitted to
# the pulse, the camera across the sample, the wave time in seconds, shown when the pulse is halfway), and
# ParaView loads it. No Python is involved (Debian's python3-paraview conflicts with the build's VTK).
#   scripts/paraview.sh WAVE_PREFIX [--time S] [--screenshot PICTURE.png]
# --time: the wave time shown first [s]. --screenshot: no window; ParaView runs under Xvfb, captures the
# view at 1600 x 400 pixels into PICTURE.png and exits (scripts/paraview/screenshot.xml).
# The run needs its VTK snapshots and index (PREFIX.pvd: wave.sh with a --vtk-dt other than 0).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
[ $# -ge 1 ] && [[ $1 != -* ]] || { sed -n 2,9p "$0"; exit 2; }
prefix=$1; shift
state_args=(); shot=""
while [ $# -gt 0 ]; do
  case $1 in -h|--help) sed -n 2,9p "$0"; exit 0 ;; esac
  [ $# -ge 2 ] || die "option $1 needs a value (see --help)"
  case $1 in
    --time) state_args+=(--time "$2") ;;
    --screenshot) shot=$2 ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
  shift 2
done
[ -f "$prefix.wave.txt" ] || die "$prefix: no wave run there (no $prefix.wave.txt)"
[ -f "$prefix.pvd" ] || die "$prefix: the run has no VTK snapshots index ($prefix.pvd); run the wave with --vtk-dt auto"
command -v paraview > /dev/null || die "ParaView is not installed (bash scripts/install-deps.sh installs Debian's paraview)"
"$BUILD/paraview-state" --run "$prefix" "${state_args[@]}"
if [ -z "$shot" ]; then
  [ -n "${DISPLAY:-}" ] || die "no display (DISPLAY is not set); use --screenshot PICTURE.png to render without one"
  exec paraview --state="$prefix.pvsm"
fi
command -v xvfb-run > /dev/null || die "xvfb-run is not installed (bash scripts/install-deps.sh installs Debian's xvfb)"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# ParaView reports the missing baseline as a failed comparison; the picture it wrote is what counts.
child xvfb-run -a -s "-screen 0 1920x1080x24" paraview --dr --state="$prefix.pvsm" \
  --test-script="$ROOT/scripts/paraview/screenshot.xml" --test-directory="$tmp" --exit > "$tmp/paraview.log" 2>&1 || true
[ -s "$tmp/screenshot.png" ] || { tail -20 "$tmp/paraview.log" >&2; die "ParaView wrote no screenshot of $prefix.pvsm"; }
mv "$tmp/screenshot.png" "$shot"
echo "paraview.sh: $shot"
