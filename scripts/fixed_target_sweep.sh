#!/usr/bin/env bash
# Fixed targets on the multibody plant beyond the shipped two: the tension-aware MPC of
# scenarios/multibody/closed_loop_fixed_target_plus_y.yaml (N = 20, Q = diag(100, 100, 100)) and the paper's
# virtual-input MPC (N = 5, Q = diag(100, 100, 200)), both with `reference.type: fixed`. Prints final errors [mm].
# Usage: scripts/fixed_target_sweep.sh [--set key=value ...]   (extra overrides go to every run)
set -euo pipefail
cd "$(dirname "$0")/.."
stylet=build/bin/stylet
base=scenarios/multibody/closed_loop_fixed_target_plus_y.yaml
out=$(mktemp -d /tmp/stylet_fixed_targets.XXXXXX)
trap 'rm -rf "$out"' EXIT
final_error() {
  python3 -c "import json, sys; print('%.3f' % json.load(open(sys.argv[1]))['final_error_mm'])" "$1/summary.json"
}
printf '%-18s %22s %22s\n' "target [mm]" "tension-aware, N 20" "virtual (paper), N 5"
for target in "0, 25, 180" "0, -25, 180" "0, 15, 120" "0, -15, 120" "0, 20, 150" "0, -20, 150" "10, -10, 160" \
              "-20, 5, 200" "12, 18, 170"; do
  "$stylet" run "$base" --out "$out/a" --set outputs.plots=false --set "reference.target_mm=[$target]" "$@" \
    > /dev/null 2>&1 || true
  "$stylet" run "$base" --out "$out/b" --set outputs.plots=false --set "reference.target_mm=[$target]" \
    --set controller.input_space=virtual --set controller.horizon=5 --set "controller.position_weight=[100, 100, 200]" \
    "$@" > /dev/null 2>&1 || true
  printf '%-18s %22s %22s\n' "($target)" "$(final_error "$out/a")" "$(final_error "$out/b")"
done
