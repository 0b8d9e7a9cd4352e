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
  libflint-arb-dev         # ball arithmetic for certified bounds (platoon certify, docs/certification.md)
  clang-14 libclang-rt-14-dev  # fuzz/: libFuzzer targets (scripts/fuzz.sh)
  python3 python3-yaml     # scripts/robustness.py (the fault matrix), scripts/check_docs.py
  libopenmpi-dev openmpi-bin  # platoon-mpi, the sweep over MPI ranks (scripts/mpi_smoke.sh; CI requires it)
  chromium-headless-shell  # renders the sweep report in a test (SweepCli.ReportRendersAndIsNotBlank)
  python3-dev pybind11-dev  # the Python module (python/, docs/python.md)
  python3-numpy python3-pytest python3-matplotlib python3-pandas  # its tests and examples
)

# Node.js and npm for the interactive sweep report (js/: Vega-Lite, and puppeteer-core for its
# browser test), from Debian unless a Node.js with npm is already there (NodeSource's nodejs
# carries its own npm, and Debian's npm would conflict with it).
if ! command -v npm >/dev/null 2>&1; then packages+=(nodejs npm); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
else
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "install-deps: installing ${missing[*]}"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# The npm packages, exactly as js/package-lock.json pins them (npm ci), into js/node_modules;
# skipped when that lock file is what was installed last. CMake reads the minified Vega files
# from there at configure time; without them the report is static (PNG/SVG) and says so.
root="$(cd "$(dirname "$0")/.." && pwd)"
if ! cmp -s "$root/js/package-lock.json" "$root/js/node_modules/.platoon-installed-lock" 2>/dev/null; then
  echo "install-deps: npm ci in js/ (Vega-Lite for the sweep report, puppeteer-core for its test)"
  # Under sudo, as the user who owns the checkout: a root-owned js/node_modules would be theirs
  # to delete by hand.
  as_user=()
  if [ "$(id -u)" -eq 0 ] && [ -n "${SUDO_USER:-}" ] && [ "$SUDO_USER" != root ]; then
    as_user=(sudo -u "$SUDO_USER")
  fi
  (cd "$root/js" && "${as_user[@]}" npm ci --no-audit --no-fund --loglevel=error)
  "${as_user[@]}" cp "$root/js/package-lock.json" "$root/js/node_modules/.platoon-installed-lock"
else
  echo "install-deps: js/node_modules is what js/package-lock.json pins"
fi
