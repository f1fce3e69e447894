#!/usr/bin/env bash
# The test suite under the sanitizers (docs/reliability.md):
#   asan  the whole suite (ctest) under AddressSanitizer + UBSan + LeakSanitizer,
#         clang-14, preset asan; the same build holds the libFuzzer targets that
#         scripts/fuzz.sh runs next (every object has fuzzer-no-link coverage)
#   tsan  the threaded parts under ThreadSanitizer, preset tsan, only their tests:
#         the thread pool, the fast engine's threads, the run recorder's writer,
#         the live view's server and session, the pacer, `rheo live`, `rheo serve`
#         and `rheo haptic` with their end-to-end tests
# Every sanitizer report (also from a program a test script starts, whose exit
# status the script may not look at) goes to a file under build/<preset>/sanitizer-logs;
# the stage fails when a test fails or when any report was written.
# Tests labelled no-sanitizer are left out (each says why in its CMakeLists).
# Usage: scripts/sanitize-tests.sh [asan|tsan|all]   (RHEO_JOBS=N: N build and test jobs)
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-all}
jobs=${RHEO_JOBS:-$(nproc)}
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
supp=$PWD/scripts/sanitizers

# fresh_logs PRESET: an empty folder for the reports of this run; prints its path.
fresh_logs() {
  local d=$PWD/build/$1/sanitizer-logs
  rm -rf "$d" && mkdir -p "$d" && echo "$d"
}

# check_logs DIR: fails, showing them, when sanitizer reports were written.
check_logs() {
  if [ -n "$(ls -A "$1")" ]; then
    echo "sanitizer reports in $1:" >&2
    head -n 60 "$1"/* >&2
    return 1
  fi
}

if [ "$what" = asan ] || [ "$what" = all ]; then
  cmake --preset asan "${launcher[@]}" > /dev/null
  cmake --build --preset asan -j "$jobs"
  logs=$(fresh_logs asan)
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:check_initialization_order=1:log_path=$logs/asan
  export UBSAN_OPTIONS=print_stacktrace=1:log_path=$logs/ubsan
  export LSAN_OPTIONS=suppressions=$supp/lsan.supp
  status=0
  ctest --preset asan -j "$jobs" || status=1
  check_logs "$logs" || status=1
  unset ASAN_OPTIONS UBSAN_OPTIONS LSAN_OPTIONS
  [ "$status" -eq 0 ] || exit 1
fi

if [ "$what" = tsan ] || [ "$what" = all ]; then
  cmake --preset tsan "${launcher[@]}" > /dev/null
  cmake --build --preset tsan -j "$jobs"  # the tsan build configures only the threaded tests (tests/CMakeLists.txt)
  logs=$(fresh_logs tsan)
  export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp:log_path=$logs/tsan
  status=0
  ctest --preset tsan -j "$jobs" || status=1
  check_logs "$logs" || status=1
  [ "$status" -eq 0 ] || exit 1
fi
