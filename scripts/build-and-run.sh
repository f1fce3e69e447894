#!/usr/bin/env bash
# Quick start, command 1: install what is missing, build in Release and run
# the main job (the built-in default scenario, the paper's 9x9x9 cube).
# Extra arguments go to `rheo run` (e.g. a scenario file, --engine fast).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
exec ./build/release/apps/rheo/rheo run "$@"
