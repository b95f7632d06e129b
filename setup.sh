#!/usr/bin/env bash
# Sets pedilab up on Debian 12: installs the Debian packages it needs (only those missing, so it
# is idempotent), then configures and builds Release into build/ (or $BUILD_DIR).
# Extra arguments go to CMake, e.g. ./setup.sh -DPEDILAB_WERROR=ON
set -euo pipefail
cd "$(dirname "$0")"

packages=(
  g++ clang libclang-rt-14-dev cmake ninja-build pkgconf git
  libeigen3-dev coinor-libipopt-dev libnlopt-dev libnlopt-cxx-dev libceres-dev
  libmujoco-dev libqhull-dev libgl-dev liburdfdom-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev libfmt-dev
  libopenmpi-dev openmpi-bin gnuplot-nox
  libegl-dev libegl-mesa0 libgl1-mesa-dri zlib1g-dev ffmpeg
  python3-dev pybind11-dev python3-numpy python3-pytest python3-scipy python3-matplotlib python3-pandas python3-yaml
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [[ $(id -u) -eq 0 ]] || sudo="sudo"
  echo "setup.sh: installing ${missing[*]}"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

build_dir=${BUILD_DIR:-build}
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build_dir" --parallel "$(nproc)"
