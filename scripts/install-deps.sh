#!/usr/bin/env bash
# Installs the Debian packages the build and tests need; installs only what is missing,
# so running it again is cheap. Needs root (or sudo) only when something is missing.
# --tests adds what only the tests use (a headless browser for the report page, the Python
# module's packages); --long also what the slow checks use (clang for the fuzzer).
set -euo pipefail
packages=(
  build-essential cmake
  libeigen3-dev         # engine: small fixed-size vectors, structure-of-arrays storage
  nlohmann-json3-dev    # loader/report: case files and result.json
  libfftw3-dev          # engine: random drives (synthesis) and their responses' spectra (Welch)
  libcli11-dev          # app: command-line parsing (subcommands, --set, help texts)
  libosmesa6-dev        # render: headless OpenGL (llvmpipe), no X server or GPU
  libfreetype-dev       # render: text in frames
  fonts-dejavu-core     # render: the font
  libpng-dev            # render: PNG files
  pkg-config            # finds osmesa
  gnuplot-nox           # report: response curves (PNG through its cairo terminal)
  ffmpeg                # render: flow.mp4 and flow.webp, the video of a run's frames
  libgtest-dev          # tests
  libbenchmark-dev      # bench
  libopenmpi-dev        # studies over MPI ranks (optional: the build works without it)
  openmpi-bin           # mpirun, for those studies and their tests
)
if [ "${1:-}" = "--tests" ] || [ "${1:-}" = "--long" ]; then
  packages+=(chromium   # tests: index.html in a real browser (headless)
    pybind11-dev python3-dev  # the Python module (built when these are present)
    python3-numpy python3-pytest python3-matplotlib)  # its tests and example
fi
if [ "${1:-}" = "--long" ]; then
  packages+=(clang libclang-rt-14-dev)  # scripts/fuzz.sh: libFuzzer with the sanitizers
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=""
[ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -qq
$sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
