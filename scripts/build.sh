#!/usr/bin/env bash
# Configures and builds stylet (Release, warnings as errors) into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSTYLET_WERROR=ON
cmake --build build -j "$(nproc)"
