#!/usr/bin/env bash
# Installs the Debian packages pliant needs and builds it in ./build (Release).
#   scripts/setup.sh                 install + configure + build
#   PLIANT_SKIP_APT=1 scripts/setup.sh   build only (packages already present)
#   PLIANT_BUILD_DIR=dir, PLIANT_CMAKE_ARGS="..." to customise.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libnlopt-dev libompl-dev ompl-demos libfcl-dev libccd-dev liboctomap-dev
  liburdfdom-dev liburdfdom-headers-dev libassimp-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libboost-program-options-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev libcli11-dev nlohmann-json3-dev
  python3 sqlite3 libbullet-dev
)

scripts/install_packages.sh setup "${packages[@]}"

build_dir="${PLIANT_BUILD_DIR:-build}"
# shellcheck disable=SC2086
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release ${PLIANT_CMAKE_ARGS:-}
cmake --build "$build_dir" -j "$(nproc)"
