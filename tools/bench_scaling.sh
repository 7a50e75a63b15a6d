#!/usr/bin/env bash
# The scaling figure of sweeps: one sweep run on 1 thread, on 2 threads, and
# as a Slurm job array of 2 tasks (1 CPU each) on a private single-node
# cluster (tools/slurm_local.sh; skipped where Slurm cannot start). Attempts
# per minute of wall time, from the first command to the last report
# (Slurm's scheduling included), speed-up over 1 thread and efficiency =
# speed-up / workers. Checks that the three give the same tables. Writes
# OUT/scaling.md (default results/scaling).
#   tools/bench_scaling.sh [OUT] [REPEATS]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/scaling}
repeats=${2:-20}
binpick=$PWD/build/src/binpick
work=$(mktemp -d /tmp/binpick_scaling.XXXXXX)
trap 'tools/slurm_local.sh stop "$work/cluster"; rm -rf "$work"' EXIT
mkdir -p "$out"
sweep=(sweep --experiment table1_1_clutter_red_11 --experiment table2_3_separated_red_8 --quick
       --repeats "$repeats" --planner gdi_share --planner oracle)
now() { date +%s.%N; }
calc() { awk "BEGIN { printf \"%.${2:-1}f\", $1 }"; }
attempts_of() { grep -v '^#' "$1/attempts.csv" | tail -n +2 | wc -l; }
runs_of() { grep -v '^#' "$1/runs.csv" | tail -n +2 | wc -l; }

# Each configuration ROUNDS times (default 3), interleaved, the median kept:
# the machines are noisy.
rounds=${ROUNDS:-3}
declare -A times
median() { tr ' ' '\n' <<< "$1" | sed '/^$/d' | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
slurm_note=""
slurm_ok=0
if conf=$(tools/slurm_local.sh start "$work/cluster" 2> "$work/slurm_start.err"); then
  eval "$conf"
  slurm_ok=1
else
  slurm_note="Slurm could not start here: $(tail -1 "$work/slurm_start.err")"
fi
for round in $(seq "$rounds"); do
  for threads in 1 2; do
    rm -rf "$work/t$threads"
    t0=$(now)
    "$binpick" "${sweep[@]}" --threads "$threads" --out "$work/t$threads" -q > /dev/null
    times[t$threads]+=" $(calc "$(now) - $t0" 2)"
  done
  if [ "$slurm_ok" = 1 ]; then
    rm -rf "$work/slurm"
    t0=$(now)
    "$binpick" "${sweep[@]}" --slurm --tasks 2 --cpus-per-task 1 --submit --out "$work/slurm" -q > /dev/null
    while squeue -h -o %j | grep -q binpick-sweep; do sleep 0.2; done
    times[array]+=" $(calc "$(now) - $t0" 2)"
    while [ -n "$(squeue -h -o %i)" ]; do sleep 0.2; done
    times[slurm]+=" $(calc "$(now) - $t0" 2)"
  fi
  echo "bench_scaling: round $round of $rounds done" >&2
done
declare -A wall
for k in "${!times[@]}"; do wall[$k]=$(median "${times[$k]}"); done

attempts=$(attempts_of "$work/t1")
runs=$(runs_of "$work/t1")
same="yes"
for d in t2 slurm; do
  [ -d "$work/$d" ] || continue
  for f in tables.md gap.md sweep.md; do cmp -s "$work/t1/$f" "$work/$d/$f" || same="no ($d/$f differs)"; done
done
row() {  # name, workers, key
  local w=${wall[$3]:-}
  [ -n "$w" ] || { echo "| $1 | $2 | - | - | - | - |"; return; }
  local speedup; speedup=$(calc "${wall[t1]} / $w" 2)
  echo "| $1 | $2 | $w | $(calc "60 * $attempts / $w") | $speedup | $(calc "100 * $speedup / $2" 0) % |"
}
{
  echo "# Sweeps: attempts per minute on 1 and 2 workers"
  echo
  echo "_binpick $("$binpick" --version | sed 's/^binpick //'), $(date -u +%Y-%m-%d), $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'))_"
  echo
  echo "The sweep: \`binpick ${sweep[*]}\`: $runs runs, $attempts attempts, the same in each row."
  echo "Wall time from the command to the report; on Slurm (a private single-node cluster, 2 array tasks of 1 CPU),"
  echo "from submission to the end of the array's last task, and to the end of the dependent report job (the"
  echo "scheduler starts jobs on ticks of a few seconds). Efficiency = speed-up over 1 thread / workers."
  echo "The same tables in every row: $same."
  echo
  echo "Median of $rounds rounds, interleaved; every round's wall times (s): 1 thread${times[t1]}; 2 threads${times[t2]};"
  echo "Slurm array${times[array]:- -}; with the report${times[slurm]:- -}."
  echo
  echo "| How | Workers | Wall (s) | Attempts per minute | Speed-up | Efficiency |"
  echo "| --- | ------: | -------: | ------------------: | -------: | ---------: |"
  row "binpick sweep --threads 1" 1 t1
  row "binpick sweep --threads 2" 2 t2
  row "binpick sweep --slurm --tasks 2: the array's tasks done" 2 array
  row "binpick sweep --slurm --tasks 2: the report job done" 2 slurm
  [ -z "$slurm_note" ] || { echo; echo "$slurm_note"; }
} > "$out/scaling.md"
cat "$out/scaling.md"
