#!/usr/bin/env bash
# Fuzzing the parsers of outside bytes (libFuzzer, ASan + UBSan; issue 13).
#
#   tools/fuzz.sh TARGET SECONDS [RUNS]
#                                  a long run of one target (fuzz_rtde, fuzz_rtde_server, fuzz_line_servers,
#                                  fuzz_urscript, fuzz_depth_stream, fuzz_cell_file, fuzz_replies,
#                                  fuzz_depth_file, fuzz_camera_yaml, fuzz_plan_config,
#                                  fuzz_experiment, fuzz_sweep_files, fuzz_mesh_import,
#                                  fuzz_catalog, fuzz_urdf); it stops after
#                                  SECONDS or after RUNS executions, whichever comes first
#   tools/fuzz.sh --ci [SECONDS]   every target: its regression inputs once, then
#                                  SECONDS (default 10) of fuzzing each; what .ci/run does
#
# Builds build-fuzz/ with clang++-14 first (-DBINPICK_FUZZ=ON). Target fuzz_NAME
# starts from tests/fuzz/corpus/NAME and tests/fuzz/regressions/NAME (with
# tests/fuzz/NAME.dict as its dictionary where there is one) and
# keeps what it finds in build-fuzz/corpus/NAME (the checked-in corpus is
# never written). A crash, leak, undefined behaviour, timeout or oversized
# allocation leaves its input in build-fuzz/artifacts/NAME/ and exits
# non-zero; make it a regression input (tests/fuzz/regressions/NAME/<what>)
# and a unit test.
set -euo pipefail
cd "$(dirname "$0")/.."

usage() { sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'; }
targets=(fuzz_rtde fuzz_rtde_server fuzz_line_servers fuzz_urscript fuzz_depth_stream fuzz_cell_file fuzz_replies fuzz_depth_file
         fuzz_camera_yaml fuzz_plan_config fuzz_experiment fuzz_sweep_files fuzz_mesh_import fuzz_catalog
         fuzz_urdf)

ci=0
if [ "${1:-}" = "--ci" ]; then
  ci=1
  seconds=${2:-10}
  run=("${targets[@]}")
elif [ $# -eq 2 ] || [ $# -eq 3 ]; then
  run=("$1")
  seconds=$2
  max_runs=${3:-}
  if ! printf '%s\n' "${targets[@]}" | grep -qx "$1"; then
    echo "fuzz.sh: no target '$1' (one of: ${targets[*]})" >&2
    exit 2
  fi
else
  usage >&2
  exit 2
fi
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "fuzz.sh: SECONDS must be a whole number of seconds, 1 or more, got '$seconds'" >&2
  exit 2
fi
if [ -n "${max_runs:-}" ] && { ! [[ "$max_runs" =~ ^[0-9]+$ ]] || [ "$max_runs" -lt 1 ]; }; then
  echo "fuzz.sh: RUNS must be a whole number of executions, 1 or more, got '$max_runs'" >&2
  exit 2
fi
if ! command -v clang++-14 >/dev/null; then
  echo "fuzz.sh: clang++-14 is missing (./tools/install_deps.sh installs it)" >&2
  exit 2
fi

cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DBINPICK_FUZZ=ON -DBINPICK_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc 2>/dev/null || echo 2)" --target "${run[@]}" >/dev/null

# Leaks inside Debian's libraries (not binpick's) are listed, with why, here.
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

status=0
for t in "${run[@]}"; do
  name=${t#fuzz_}
  bin=build-fuzz/tests/fuzz/$t
  corpus=build-fuzz/corpus/$name
  artifacts=build-fuzz/artifacts/$name/
  mkdir -p "$corpus" "$artifacts"
  seeds=(tests/fuzz/corpus/"$name")
  [ -d tests/fuzz/regressions/"$name" ] && seeds+=(tests/fuzz/regressions/"$name")
  if [ $ci -eq 1 ] && [ -d tests/fuzz/regressions/"$name" ]; then
    # Every regression input once, as a plain run of the target.
    if ! "$bin" -runs=1 tests/fuzz/regressions/"$name"/* >"$artifacts/regressions.log" 2>&1; then
      echo "fuzz.sh: $t fails on a regression input (build-fuzz/artifacts/$name/regressions.log)" >&2
      status=1
      continue
    fi
  fi
  log=build-fuzz/artifacts/$name/fuzz.log
  dict=()
  [ -f tests/fuzz/"$name".dict ] && dict=(-dict=tests/fuzz/"$name".dict)
  limit=()
  [ -n "${max_runs:-}" ] && limit=(-runs="$max_runs")
  start=$SECONDS
  if "$bin" -max_total_time="$seconds" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "${dict[@]}" \
      -artifact_prefix="$artifacts" "$corpus" "${seeds[@]}" >"$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    echo "fuzz.sh: $t: $runs executions in $((SECONDS - start)) s, nothing found (corpus $(ls "$corpus" | wc -l) inputs)"
  else
    echo "fuzz.sh: $t FOUND something: $(grep -m1 -E 'ERROR|runtime error|Test unit written' "$log" || true)" >&2
    echo "fuzz.sh:   the input and the log are in build-fuzz/artifacts/$name/" >&2
    status=1
  fi
done
exit $status
