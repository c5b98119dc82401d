#!/usr/bin/env bash
# Installs the Debian 12 packages spall needs to build, test and plot (see README).
set -euo pipefail
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
pkgs=(cmake g++ make
  libeigen3-dev libtbb-dev
  libboost-dev libboost-program-options-dev libboost-mpi-dev openmpi-bin
  libvtk9-dev python3-vtk9 python3-numpy python3-matplotlib
  catch2 libbenchmark-dev clang-format)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
