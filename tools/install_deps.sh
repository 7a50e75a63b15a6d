#!/usr/bin/env bash
# Installs, with apt-get, every Debian 12 package binpick needs to build, test
# and run. Idempotent: packages already installed are left alone, and apt-get
# is not called at all when nothing is missing.
set -euo pipefail

packages=(
  build-essential cmake git pkg-config
  libeigen3-dev libopencv-dev
  # PNG and TIFF depth files and pictures (binpick::io reads and writes them itself).
  libpng-dev libtiff-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev libspdlog-dev
  liburdfdom-dev
  # The MuJoCo cell: MuJoCo 2.2.2 (its CMake package names libqhull's headers),
  # OSMesa for off-screen rendering, and the stock viewer mujoco-simulate.
  libmujoco-dev libqhull-dev libosmesa6-dev libmujoco-samples
  # Importing user meshes: assimp reads them, HACD (Bullet extras) decomposes them.
  libassimp-dev libbullet-extras-dev
  # The real cell: the Kinect V1 through libfreenect (pkg-config finds it).
  libfreenect-dev
  # Sweeps on Slurm: sbatch and squeue, and the daemons of the single-node
  # cluster that the test of `binpick sweep --slurm` starts (tools/slurm_local.sh).
  slurm-client slurmctld slurmd munge
  # The results' plots: PLplot in-process, its SVG driver and its cairo one
  # (PNG drawn into memory).
  libplplot-dev plplot-driver-cairo
  # SHA-256 (OpenSSL's libcrypto): a results folder's configuration id, an imported mesh's hash.
  libssl-dev
  # The results page (index.html): Markdown tables to HTML with cmark-gfm.
  libcmark-gfm-dev libcmark-gfm-extensions-dev
  # Fuzzing the parsers (tools/fuzz.sh): clang with libFuzzer and the sanitizers.
  clang-14 libclang-rt-14-dev
)

# --test: also what only the tests need: Debian's Chromium, which opens the
# results page headless (tests/cli/results_page_test.cpp).
if [ "${1:-}" = "--test" ]; then
  packages+=(chromium)
elif [ $# -gt 0 ]; then
  echo "usage: install_deps.sh [--test]" >&2
  exit 2
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
