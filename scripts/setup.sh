#!/usr/bin/env bash
# Install every Debian package footbench needs to build, test and plot (Debian 12 "bookworm").
# A fresh machine has only the compiler, CMake, GoogleTest and Google Benchmark.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
PACKAGES=(
  build-essential cmake git
  libeigen3-dev            # linear algebra
  libceres-dev             # equilibrium solves (Ceres 2.1)
  libnlopt-cxx-dev         # calibration, cross-check (NLopt 2.7)
  gnuplot-nox              # plots (pngcairo, pdfcairo, svg)
  libgnuplot-iostream-dev libboost-iostreams-dev libboost-filesystem-dev libboost-system-dev
  libtomlplusplus-dev      # model / experiment files (TOML)
  libcli11-dev             # command line
  nlohmann-json3-dev       # report.json, manifest.json
  libpugixml-dev           # OpenSim .osim import (XML)
  libgtest-dev libgmock-dev libbenchmark-dev
  libsimbody-dev           # tests only: Simbody as an independent oracle of the body-tree dynamics
  slurm-wlm munge          # footbench sweep slurm: the single-node cluster of tests/slurm/run_cluster_test.sh
  coinor-libipopt-dev pkg-config  # optimal control (IPOPT 3.11.9 with MUMPS; CMake finds it by pkg-config)
  libopenblas-dev          # makes MUMPS faster (the libblas.so.3 alternative IPOPT uses at run time)
  clang libclang-rt-14-dev libfuzzer-14-dev  # scripts/test_sanitizers.sh, scripts/fuzz.sh: clang 14 with the
                           # libFuzzer, ASan, UBSan and TSan runtimes (--no-install-recommends skips clang-rt)
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi
