#!/usr/bin/env bash
# slurm_local.sh - a private single-node Slurm 22.05 cluster for tests.
#
# Used by the CI tests of `binpick sweep --slurm`: they need a real Slurm to
# submit a job array and a job that depends on it, all on one machine.
# Every file of the cluster (munge socket, pid/log/seed files, slurm.conf,
# state and spool folders) lives under STATE_DIR, and its ports are picked
# at random among the free ones, so two clusters on one host do not collide.
#
# Usage:
#   eval "$(tools/slurm_local.sh start STATE_DIR)"   # prints: export SLURM_CONF=...
#   trap 'tools/slurm_local.sh stop STATE_DIR' EXIT
#   sbatch --parsable --array=0-3 ... ; squeue -h -j JOBID ...
#   tools/slurm_local.sh stop STATE_DIR
#
# `start` exits 77 (the test "skip" code) with one line on stderr beginning
# "slurm_local: cannot start a Slurm cluster: " when Slurm cannot run here.
# Needs root (no systemd) and the Debian 12 packages
#   slurmctld slurmd slurm-client munge
set -u

usage() { echo "usage: $0 start STATE_DIR | stop STATE_DIR" >&2; exit 2; }
log() { echo "slurm_local: $*" >&2; }

# Folder holding the munge socket, key, pid, log and seed files.
munge_dir() { cat "$1/munge_dir" 2>/dev/null || echo "$1/munge"; }

# The pid in pid file $1 if that process still runs under the name $2.
pid_of() {
  local pid
  pid=$(cat "$1" 2>/dev/null) || return 1
  [[ $pid =~ ^[0-9]+$ ]] && [ "$(cat /proc/"$pid"/comm 2>/dev/null)" = "$2" ] && echo "$pid"
}

# Does one of the pids $1 still run? (A zombie waiting for its reaper does not count.)
alive() { local p; for p in $1; do ps -o stat= -p "$p" | grep -qv '^Z' && return 0; done; return 1; }

stop() {
  local s m pids="" p
  s=$(cd "$1" 2>/dev/null && pwd) || return 0   # no folder: nothing runs
  m=$(munge_dir "$s")
  for p in "$s/slurmd.pid:slurmd" "$s/slurmctld.pid:slurmctld" "$m/munged.pid:munged"; do
    pids+=" $(pid_of "${p%:*}" "${p##*:}")"
  done
  # Running jobs outlive slurmd and slurmstepd ignores SIGTERM: kill each
  # slurmstepd of this cluster (it has SLURM_CONF=our conf from slurmd) and
  # every process in its session.
  for p in $(pgrep -x slurmstepd 2>/dev/null); do
    grep -qzx "SLURM_CONF=$s/slurm.conf" "/proc/$p/environ" 2>/dev/null || continue
    # shellcheck disable=SC2046  # one word per pid
    kill -KILL $(ps -o pid= -s "$(ps -o sid= -p "$p")") 2>/dev/null
  done
  for p in $pids; do kill -TERM "$p" 2>/dev/null; done
  for _ in $(seq 30); do   # up to 3 s
    alive "$pids" || break
    sleep 0.1
  done
  for p in $pids; do kill -KILL "$p" 2>/dev/null; done
  # A short munge folder outside STATE_DIR is ours to remove.
  if [ -f "$s/munge_dir" ] && [[ $m == /tmp/slurm_munge.* ]]; then rm -rf "$m"; fi
  rm -f "$s/munge_dir"
  return 0
}

# " [log: last error lines]" of a log file (else its last lines), on one line.
tail_of() {
  local l
  [ -s "$1" ] || return
  l=$(grep -iE 'error|fatal' "$1" | tail -n 3)
  echo " [$(basename "$1"): $(printf '%s\n' "${l:-$(tail -n 3 "$1")}" | paste -sd '|')]"
}

fail() {
  local msg="$1${2:+$(tail_of "$2")}"
  [ -n "${STARTED:-}" ] && stop "$S"
  echo "slurm_local: cannot start a Slurm cluster: $msg" >&2
  exit 77
}

# A random port in 20000-40000 that nothing listens on and that is not $1.
port_used() { ss -ltnH "( sport = :$1 )" 2>/dev/null | grep -q . || (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
free_port() {
  local p
  while p=$((20000 + RANDOM % 20001)); port_used "$p" || [ "$p" = "${1:-}" ]; do :; done
  echo "$p"
}

start() {
  local c m sock conf mem ctl_port d_port state
  for c in munged munge unmunge slurmctld slurmd sinfo runuser; do
    command -v "$c" >/dev/null || fail "command '$c' not found (apt-get install slurmctld slurmd slurm-client munge)"
  done
  [ "$(id -u)" = 0 ] || fail "needs root (running as $(id -un))"
  id munge >/dev/null 2>&1 || fail "no 'munge' user"
  mkdir -p "$S" || fail "cannot create $S"
  S=$(cd "$S" && pwd) STARTED=1
  stop "$S"   # a cluster left running in this folder

  # munged runs as the munge user in a folder it owns; a unix socket path
  # must stay short (~108 bytes) and munge must be able to reach the folder.
  m="$S/munge"
  rm -rf "$m"; mkdir -p "$m" && chown munge: "$m" && chmod 755 "$m"
  if [ ${#m} -gt 80 ] || ! runuser -u munge -- test -w "$m"; then
    rm -rf "$m"
    m=$(mktemp -d /tmp/slurm_munge.XXXXXX) && chown munge: "$m" && chmod 755 "$m" ||
      fail "cannot make a munge folder"
    echo "$m" >"$S/munge_dir"
  fi
  sock="$m/munge.socket.2"
  local key=/etc/munge/munge.key
  if ! runuser -u munge -- test -r "$key"; then   # no usable key: a private one
    key="$m/munge.key"
    head -c 1024 /dev/urandom >"$key" && chown munge: "$key" && chmod 400 "$key" ||
      fail "cannot make a munge key"
  fi
  log "starting munged ($sock)"
  runuser -u munge -- munged --socket="$sock" --key-file="$key" --pid-file="$m/munged.pid" \
    --log-file="$m/munged.log" --seed-file="$m/munged.seed" 2>"$S/munged.err" ||
    fail "munged did not start" "$S/munged.err"
  { munge -S "$sock" -n | unmunge -S "$sock" >/dev/null; } 2>"$S/munge.err" ||
    fail "munge check 'munge -n | unmunge' failed" "$S/munge.err"

  state="$S/state"
  rm -rf "$state" "$S/spool"; mkdir -p "$state" "$S/spool"
  ctl_port=$(free_port); d_port=$(free_port "$ctl_port")
  # RealMemory a bit under the free memory: more than slurmd finds marks the node INVAL.
  mem=$(awk '/^MemAvailable:/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
  conf="$S/slurm.conf"
  cat >"$conf" <<EOF
ClusterName=local
SlurmctldHost=localhost
SlurmctldPort=$ctl_port
SlurmdPort=$d_port
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$sock
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MailProg=/bin/true
StateSaveLocation=$state
SlurmdSpoolDir=$S/spool
SlurmctldPidFile=$S/slurmctld.pid
SlurmdPidFile=$S/slurmd.pid
SlurmctldLogFile=$S/slurmctld.log
SlurmdLogFile=$S/slurmd.log
NodeName=localhost CPUs=$(nproc) RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES State=UP MaxTime=INFINITE
EOF
  export SLURM_CONF="$conf"   # slurmd and its slurmstepds keep it: stop finds them by it
  log "starting slurmctld (port $ctl_port) and slurmd (port $d_port)"
  # Both may fork and return 0 even when they fail: the logs and sinfo tell.
  slurmctld -i -f "$conf" 2>>"$S/slurmctld.log" || fail "slurmctld failed" "$S/slurmctld.log"
  slurmd -f "$conf" 2>>"$S/slurmd.log" || fail "slurmd failed" "$S/slurmd.log"
  local t0=$SECONDS st=""
  while [ $((SECONDS - t0)) -lt 30 ]; do
    st=$(timeout 5 sinfo -h -o %T 2>/dev/null)
    [ "$st" = idle ] || [ "$st" = inval ] && break   # inval: the node does not fit slurm.conf
    sleep 0.2
  done
  [ -n "$(pid_of "$S/slurmctld.pid" slurmctld)" ] || fail "slurmctld is not running" "$S/slurmctld.log"
  [ "$st" = inval ] && fail "node state 'inval'" "$S/slurmctld.log"
  [ "$st" = idle ] || fail "node not idle after 30 s (state '${st:-none}')" "$S/slurmd.log"
  log "cluster up in $S"
  printf 'export SLURM_CONF=%q\n' "$conf"
}

[ $# -eq 2 ] || usage
S=$2
case $1 in
  start) start ;;
  stop) stop "$S" ;;
  *) usage ;;
esac
