#!/usr/bin/env bash
# The whole test suite under sanitizers (issue 13), in its own build folder.
#
#   tools/sanitize.sh address [CTEST ARGS...]   AddressSanitizer + UndefinedBehaviorSanitizer
#                                               (LeakSanitizer too), in build-asan/
#   tools/sanitize.sh thread [CTEST ARGS...]    ThreadSanitizer, in build-tsan/
#   tools/sanitize.sh KIND --targets 'T1 T2' [CTEST ARGS...]
#                                               builds only those targets (and what
#                                               they need); pass ctest a -R or -L to match
#
# Every binpick translation unit, test and executable is instrumented
# (-DBINPICK_SANITIZE=...); Debian's libraries are not. A report ends the
# process with an error, so the test that met it fails and ctest prints the
# report. Reports inside Debian's libraries, not binpick's, are suppressed
# with a reason in tests/sanitize/*.supp. Extra arguments go to ctest, e.g.
# `-L unit` or `-R Rtde`.
set -euo pipefail
cd "$(dirname "$0")/.."

usage() { sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; }
case "${1:-}" in
  address) sanitizers=address,undefined build=build-asan ;;
  thread) sanitizers=thread build=build-tsan ;;
  -h | --help) usage; exit 0 ;;
  *) usage >&2; exit 2 ;;
esac
shift
targets=()
if [ "${1:-}" = "--targets" ]; then
  read -r -a targets <<<"${2:?--targets needs a list of build targets}"
  shift 2
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBINPICK_SANITIZE="$sanitizers" \
  -DBINPICK_WERROR="${BINPICK_WERROR:-OFF}" >/dev/null
cmake --build "$build" -j"$jobs" ${targets[@]:+--target "${targets[@]}"}

supp=$PWD/tests/sanitize
export ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp${TSAN_OPTIONS:+:$TSAN_OPTIONS}"
ctest --test-dir "$build" --output-on-failure -j"$jobs" "$@"
