#!/usr/bin/env bash
# Quick start, command 2: install what is missing, build in Release and run
# the whole test suite (CTest). With CI=true warnings are errors.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
cmake --preset release -DRHEO_WERROR="$werror" >/dev/null
cmake --build --preset release -j "$(nproc)"
ctest --preset release -j "$(nproc)" "$@"
