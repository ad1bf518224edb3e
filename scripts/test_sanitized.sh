#!/usr/bin/env bash
# Builds into build-sanitize/ with AddressSanitizer and UndefinedBehaviorSanitizer and runs every test there.
# Any report fails the run (halt_on_error; UBSan does not recover).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTYLET_WERROR=ON -DSTYLET_SANITIZE=ON
cmake --build build-sanitize -j "$(nproc)"
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=0
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# A failing test runs once more: the bench's real-time tests hold the device's 100 ms watchdog, which this
# build (4-7x slower solves) sometimes misses on a loaded 2-core machine. A sanitizer report halts the try it
# happens in, so a deterministic memory or UB error fails both and the run; the Release run (scripts/test.sh)
# has no second try.
ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" --repeat until-pass:2
