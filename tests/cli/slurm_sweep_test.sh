#!/usr/bin/env bash
# binpick sweep --slurm --submit on a private single-node Slurm cluster
# (tools/slurm_local.sh): a job array of 2 tasks and the report job after it
# give the same tables, byte for byte, as the same sweep run here in one
# piece. Exits 77 (ctest: skipped) with the reason where Slurm cannot start.
# Usage: slurm_sweep_test.sh BINPICK SOURCE_DIR
set -euo pipefail
binpick=$1
root=$2
work=$(mktemp -d /tmp/binpick_slurm.XXXXXX)
trap '"$root/tools/slurm_local.sh" stop "$work/cluster"; rm -rf "$work"' EXIT

conf=$("$root/tools/slurm_local.sh" start "$work/cluster") || exit $?  # 77: skip
eval "$conf"

sweep=(sweep --experiment table1_1_clutter_red_11 --experiment table2_3_separated_red_8 --quick --repeats 2
       --planner gdi --planner oracle)
"$binpick" "${sweep[@]}" --threads 2 --out "$work/local" -q > /dev/null
"$binpick" "${sweep[@]}" --slurm --tasks 2 --submit --out "$work/slurm"

# The array's tasks and then the report job run; wait for the queue to empty.
for _ in $(seq 600); do
  [ -z "$(squeue -h -o %i)" ] && break
  sleep 1
done
if [ -n "$(squeue -h -o %i)" ]; then
  echo "slurm_sweep_test: the jobs did not finish in 600 s:" >&2
  squeue >&2
  exit 1
fi
fail=0
for f in tables.md gap.md sweep.md experiments.json; do
  if ! cmp -s "$work/local/$f" "$work/slurm/$f"; then
    echo "slurm_sweep_test: $f differs between the local sweep and the Slurm job array" >&2
    fail=1
  fi
done
# runs.csv but its wall times (the last column).
if ! diff <(sed 's/,[^,]*$//' "$work/local/runs.csv") <(sed 's/,[^,]*$//' "$work/slurm/runs.csv") > /dev/null; then
  echo "slurm_sweep_test: runs.csv differs" >&2
  fail=1
fi
runs=$(ls "$work/slurm/runs" | grep -c 'json$' || true)
if [ "$runs" -ne 8 ]; then
  echo "slurm_sweep_test: $runs run records, expected 8" >&2
  fail=1
fi
for log in "$work"/slurm/slurm/*.out; do
  if [ "$fail" -ne 0 ]; then echo "--- $log" >&2; tail -5 "$log" >&2; fi
done
[ "$fail" -eq 0 ] && echo "slurm_sweep_test: the job array's tables equal the local sweep's (8 runs, 2 tasks)"
exit "$fail"
