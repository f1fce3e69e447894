#!/usr/bin/env bash
# clang-tidy (the checks of .clang-tidy) over every source of src/ and apps/,
# and the project headers they include, in parallel (run-clang-tidy-14). Uses
# the compile commands of the asan preset's build (clang-14, as the checks
# parse), configuring it when needed, from a copy in build/tidy, so that a
# reconfigure of build/asan meanwhile (.ci/run runs this beside the build)
# never changes them under it. Exit 1 on any finding.
# Usage: scripts/tidy.sh [--deep] [FILE-REGEX]   (RHEO_JOBS=N: N parallel clang-tidy)
#   --deep  the static analyzer in its default deep mode instead of .clang-tidy's
#           shallow one (1.6x the time on apps/rheo/cmd_run.cpp; docs/reliability.md, section 3)
set -euo pipefail
cd "$(dirname "$0")/.."
deep=()
if [ "${1:-}" = --deep ]; then
  deep=(-extra-arg=-Xclang -extra-arg=-analyzer-config -extra-arg=-Xclang -extra-arg=mode=deep)
  shift
fi
[ -f build/asan/compile_commands.json ] || cmake --preset asan > /dev/null
mkdir -p build/tidy
cp build/asan/compile_commands.json build/tidy/compile_commands.json
# Generated sources (the built-in scenarios) are not checked; the headers they need exist at configure time.
run-clang-tidy-14 -quiet -p build/tidy -j "${RHEO_JOBS:-$(nproc)}" "${deep[@]}" "${1:-$PWD/(src|apps)/.*\.cpp$}" \
  > build/tidy/tidy.log 2>&1 || { grep -E 'error:|warning:' build/tidy/tidy.log | sort -u >&2; exit 1; }
echo "clang-tidy: no findings"
