#!/usr/bin/env bash
# Installs every build, test and plot dependency of platoon from Debian's packages.
# Idempotent: packages already present are skipped by apt-get; safe to run twice.
# Nothing is downloaded at configure or build time; this script is the only install step.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libeigen3-dev            # matrices: H = L + B, Lyapunov equation, least squares
  libsundials-dev          # CVODE integrator
  libboost-graph-dev       # topology digraph, spanning-tree test
  libbenchmark-dev         # bench/
  librapidcheck-dev        # property tests
  googletest libgtest-dev  # unit tests
  libcli11-dev             # command line
  libyaml-cpp-dev          # scenario files
  nlohmann-json3-dev       # summary.json, verify.json
  libfmt-dev               # formatting
  gnuplot-nox              # plots (optional at run time)
  libnlopt-cxx-dev         # the falsifier's local searches (platoon falsify, docs/falsify.md)
  clang-14 libclang-rt-14-dev  # fuzz/: libFuzzer targets (scripts/fuzz.sh)
  python3 python3-yaml     # scripts/robustness.py (the fault matrix), scripts/check_docs.py
  libopenmpi-dev openmpi-bin  # the optional MPI sweep build (-DPLATOON_MPI=ON, scripts/mpi_smoke.sh)
  chromium-headless-shell  # renders the sweep report in a test (SweepCli.ReportRendersAndIsNotBlank)
  python3-dev pybind11-dev  # the Python module (python/, docs/python.md)
  python3-numpy python3-pytest python3-matplotlib python3-pandas  # its tests and examples
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
