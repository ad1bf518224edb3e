#!/usr/bin/env bash
# Directional-asymmetry sweep: the bench-condition scenario (scenarios/multibody/asymmetry/
# bench_target_plus_y_shared_c.yaml: Ts 1 s, paper MPC, tendon 1 channel offset) over targets in both bending
# directions, once with one shared c and once with the per-tendon calibration. Prints final errors [mm].
# Usage: scripts/asymmetry_sweep.sh [--set key=value ...]   (extra overrides go to every run)
set -euo pipefail
cd "$(dirname "$0")/.."
stylet=build/bin/stylet
base=scenarios/multibody/asymmetry/bench_target_plus_y_shared_c.yaml
shared=$(realpath scenarios/multibody/calibrated/default_calibration.yaml)
per_tendon=$(realpath scenarios/multibody/asymmetry/per_tendon_calibration.yaml)
out=$(mktemp -d /tmp/stylet_asymmetry.XXXXXX)
trap 'rm -rf "$out"' EXIT
final_error() {
  python3 -c "import json, sys; print('%.3f' % json.load(open(sys.argv[1]))['final_error_mm'])" "$1/summary.json"
}
printf '%-9s %-9s %16s %16s\n' "lateral" "depth" "shared c" "per-tendon c"
for target in "6 100" "8 120" "9 100" "10 100" "10 110" "11 100" "12 110" "20 120"; do
  read -r lateral depth <<< "$target"
  for sign in 1 -1; do
    y=$((sign * lateral))
    row=()
    for calibration in "$shared" "$per_tendon"; do
      run="$out/run"
      "$stylet" run "$base" --out "$run" --set outputs.plots=false --set "reference.target_mm=[0, $y, $depth]" \
        --set "controller.mapping.calibration_file=$calibration" "$@" > /dev/null 2>&1 || true
      row+=("$(final_error "$run")")
    done
    printf '%-9s %-9s %16s %16s\n' "y=$y" "z=$depth" "${row[0]}" "${row[1]}"
  done
done
