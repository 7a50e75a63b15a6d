#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (the README's second
# Quick start command). Extra arguments go to ctest, e.g. -L cli.
# BINPICK_WERROR=ON turns warnings into errors (CI does).
set -euo pipefail
cd "$(dirname "$0")/.."
./tools/install_deps.sh --test
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBINPICK_WERROR="${BINPICK_WERROR:-OFF}"
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs" "$@"
