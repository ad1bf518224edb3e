#!/usr/bin/env bash
# Configures and builds stylet (Release, warnings as errors) into build/.
#   bash scripts/build.sh            everything: the command, its plugins, tests, examples and benchmarks
#   bash scripts/build.sh stylet     only the command and the plugins it loads (what the main job runs)
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSTYLET_WERROR=ON
if [ $# -gt 0 ]; then
  cmake --build build -j "$(nproc)" --target "$@"
else
  cmake --build build -j "$(nproc)"
fi
