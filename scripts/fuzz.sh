#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (AddressSanitizer + UndefinedBehaviorSanitizer) into build-fuzz/ and
# runs each on a seed corpus made from scenarios/ and tests/broken_scenarios/.
#   scripts/fuzz.sh                 # a short run of each target (CI): 20000 executions
#   scripts/fuzz.sh --runs 1000000  # the long run the README quotes
#   scripts/fuzz.sh --seconds 600   # or by time
set -euo pipefail
cd "$(dirname "$0")/.."
limit=(-runs=20000)
case "${1:-}" in
  --runs) limit=(-runs="$2") ;;
  --seconds) limit=(-max_total_time="$2") ;;
  "") ;;
  *) echo "usage: scripts/fuzz.sh [--runs N | --seconds S]" >&2; exit 2 ;;
esac
bash scripts/install_dependencies.sh
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTYLET_FUZZ=ON \
  -DSTYLET_SANITIZE=ON -DSTYLET_WERROR=OFF > build-fuzz.configure.log
cmake --build build-fuzz --target stylet_fuzzers -j "$(nproc)"
rm -f build-fuzz.configure.log

corpus=build-fuzz/corpus
mkdir -p "$corpus/scenario" "$corpus/csv" "$corpus/calibration" "$corpus/camera" "$corpus/protocol" \
  "$corpus/study" "$corpus/expression" "$corpus/plan"
# Named by their paths: scenarios in different folders share file names.
for file in scenarios/*/*.yaml scenarios/*/*/*.yaml tests/broken_scenarios/*.yaml; do
  cp "$file" "$corpus/scenario/${file//\//_}"
done
# A scenario that passes the loader up to the camera sensor's check (in stylet-media.so): the shipped camera
# scenarios stop earlier in the corpus folder, where their relative calibration files are not.
printf 'reference: {type: fixed, target_mm: [0, 10, 100]}\nsensor: {type: camera, views: 2}\n' \
  > "$corpus/scenario/camera_sensor_minimal.yaml"
cp tests/broken_scenarios/*.csv "$corpus/csv/"
printf 'time_s,x_mm,y_mm,z_mm\n0,0,0,0\n1,0,1,20\n2,0,3,40\n' > "$corpus/csv/waypoints.csv"
printf 'tendon,tension_N,x_mm,y_mm,z_mm\n1,2,0,0,0\n1,2,0,0.5,20\n1,2,0,2,40\n' > "$corpus/csv/trajectories.csv"
cp scenarios/multibody/calibrated/*.yaml tests/broken_scenarios/calibration_files/*.yaml "$corpus/calibration/"
cp scenarios/camera/calibrated/*.yaml tests/broken_scenarios/camera_files/*.yaml "$corpus/camera/"
# The protocol decoder's seed: a heartbeat frame's header and payload without its CRC (the fuzzer finds frames).
printf '\xa5\x5a\x01\x0a\x01\x00\x08\x00\x00\x00\x00\x00\x00\x00\x00\x00' > "$corpus/protocol/heartbeat"

# Study files (read beside links to scenarios/*, so their relative paths resolve), their derived
# expressions, and plan options as texts.
cp scenarios/studies/*.yaml tests/broken_studies/*.yaml "$corpus/study/"
i=0
for expression in 'depth_mm * side' 'sqrt(abs(side)) + max(depth_mm, 2) ^ 2' \
    '-(-(1 + depth_mm)) / atan2(side, 3)' 'round(depth_mm / 10) * 10 - floor(1.5e1)'; do
  printf '%s' "$expression" > "$corpus/expression/seed$((i += 1))"
done
printf '\0014\00410.0\0030.5\00425.0' > "$corpus/plan/defaults"
printf '\0012\003inf\003nan\0041e99' > "$corpus/plan/not_finite"
cp fuzz/seeds/plan/* "$corpus/plan/"  # inputs the fuzzer once found, kept as regressions

export STYLET_PLUGIN_PATH=$PWD/build-fuzz/bin
export ASAN_OPTIONS=detect_leaks=0  # libFuzzer's own bookkeeping; leaks are the sanitizer build's job
status=0
for target in scenario_loader:scenario csv_readers:csv calibration_file:calibration camera_file:camera \
    bench_protocol:protocol study_file:study study_expression:expression plan_options:plan; do
  name=${target%%:*}
  echo "fuzz: ${name}_fuzzer ${limit[*]}"
  if ! build-fuzz/bin/${name}_fuzzer "${limit[@]}" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
      -artifact_prefix=build-fuzz/crash- "$corpus/${target##*:}" > "build-fuzz/${name}.log" 2>&1; then
    echo "fuzz: ${name}_fuzzer FAILED (build-fuzz/${name}.log, build-fuzz/crash-*)"
    tail -40 "build-fuzz/${name}.log"
    status=1
  fi
  grep -E "stat::number_of_executed_units|Done [0-9]+ runs" "build-fuzz/${name}.log" | tail -2 || true
done
exit $status
