#!/usr/bin/env bash
# Installs the Debian packages liggghts-rough needs, only those that are missing.
# Idempotent and quiet when everything is already there. Needs root (or sudo) to install.
set -euo pipefail

packages=(
  liggghts libliggghts-dev          # LIGGGHTS-PUBLIC 3.8 binary, library and (incomplete) headers
  libopenmpi-dev openmpi-bin        # MPI that LIGGGHTS was built against
  libvtk9-dev                       # VTK readers for the postprocessors
  libfftw3-dev                      # spectra of received signals
  cmake g++ make                    # build
  libgtest-dev                      # unit tests
  gnuplot-nox                       # PNG figures of the postprocessors (pngcairo)
  libeigen3-dev libspectra-dev      # sparse stiffness matrix and its largest eigenvalue (critical time step)
  libtomlplusplus-dev               # study files and manifests (TOML)
  libcli11-dev                      # the tools' command lines
  libboost-dev                      # Boost.Math (header-only): the normal quantile of roughness distributions
  bsdextrautils                     # `column` for the benchmarks' tables (bench/; priority optional in Debian 12)
  paraview xvfb xauth               # scripts/paraview.sh; its screenshots (tests) run ParaView under Xvfb
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
# --no-install-recommends: the recommends pull python3-paraview, which conflicts with python3-vtk9.
"${sudo_cmd[@]}" apt-get update -qq >/dev/null
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
