#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job (the README's first
# Quick start command): `binpick reproduce`, every experiment of
# scenes/experiments (the paper's Tables I-III) in the simulated cell, on
# every core, writing results/ (tables.md, the attempt logs, pictures).
# Extra arguments go to `binpick reproduce` (e.g. --quick, --out DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
./tools/install_deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$jobs" --target binpick
./build/src/binpick reproduce "$@"
