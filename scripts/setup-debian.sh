#!/usr/bin/env bash
# Installs every Debian 12 package arcverify needs to build, test and report.
# Idempotent: when everything is present it only checks (dpkg-query) and returns.
# Usage: scripts/setup-debian.sh   (as root, or with sudo available)
set -euo pipefail

packages=(
  # toolchain
  gcc g++ make cmake pkg-config git clang-format ca-certificates
  # lint (clang_tidy test; run-clang-tidy is a Python script) and scripts/compare-results
  clang-tidy python3
  # solver core
  libboost-dev libboost-system-dev
  # general polynomial family (solver/general_poly): coefficient vectors, small dense algebra
  libeigen3-dev
  # optimizers
  coinor-libipopt-dev libnlopt-cxx-dev
  # ball arithmetic: the certified reference's interval proved (verify/proof)
  libflint-arb-dev
  # scripts/reference-lambda2: the 50-digit values of lambda2* in tests/data/lambda2_reference.csv
  python3-mpmath
  # ipopt.pc links -llapack -lblas, which coinor-libipopt-dev does not pull in
  liblapack-dev libblas-dev
  # command line, grid files, JSON, formatting
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libfmt-dev
  # the history store of nightly runs (verify/history)
  libsqlite3-dev
  # bundles (verify/bundle): SHA-256 by OpenSSL's EVP, tar.gz read and written by libarchive
  libssl-dev libarchive-dev
  # tests and benchmarks
  libboost-test-dev libbenchmark-dev parallel
  # plots
  libgnuplot-iostream-dev libboost-iostreams-dev libboost-filesystem-dev gnuplot-nox
  # report tests: XML well-formedness of report.html
  libxml2-utils
  # the sanitized tree (tests/sanitized_tree.cmake: ASan, UBSan) and its fuzz targets (libFuzzer)
  clang libfuzzer-14-dev libclang-rt-14-dev
  # the Python module (python/): pybind11 to build it, Python.h (python3-dev), pandas for its
  # DataFrames, pytest for its tests, matplotlib for examples/python/explore.py
  pybind11-dev python3-pybind11 python3-dev python3-pandas python3-pytest python3-matplotlib
  # the man page, generated at build time from the command's own --help; man-db's `man` reads
  # it in the README's tour, which the readme_tour test runs as printed
  help2man man-db
  # the single-node Slurm cluster the job-array test starts itself
  slurm-wlm munge
  # the nightly recipes' test: systemd-analyze verify on the units, the CI files parsed as YAML
  systemd python3-yaml
  # the pages' test: report.html, trend.html and paper.html laid out in headless Chromium
  chromium
  # the Debian package's test (cpack -G DEB): dpkg-shlibdeps computes its dependencies, lintian
  # judges it
  dpkg-dev lintian
  # scripts/fresh-debian: the release tarball and the .deb tried in a fresh debootstrap'd bookworm
  debootstrap
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
