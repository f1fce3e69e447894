#!/usr/bin/env bash
# clang-tidy (the checks of .clang-tidy) over every source of src/ and apps/,
# and the project headers they include, in parallel (run-clang-tidy-14). Uses
# the compile commands of the asan preset's build (clang-14, as the checks
# parse), configuring it when needed, from a copy in build/tidy, so that a
# reconfigure of build/asan meanwhile (.ci/run runs this beside the build)
# never changes them under it. Exit 1 on any finding.
# Usage: scripts/tidy.sh [FILE-REGEX]   (RHEO_JOBS=N: N parallel clang-tidy)
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build/asan/compile_commands.json ] || cmake --preset asan > /dev/null
mkdir -p build/tidy
cp build/asan/compile_commands.json build/tidy/compile_commands.json
# Generated sources (the built-in scenarios) are not checked; the headers they need exist at configure time.
run-clang-tidy-14 -quiet -p build/tidy -j "${RHEO_JOBS:-$(nproc)}" "${1:-$PWD/(src|apps)/.*\.cpp$}" \
  > build/tidy/tidy.log 2>&1 || { grep -E 'error:|warning:' build/tidy/tidy.log | sort -u >&2; exit 1; }
echo "clang-tidy: no findings"
