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
targets="[[0, 25, 180], [0, -25, 180], [0, 15, 120], [0, -15, 120], [0, 20, 150], [0, -20, 150], [10, -10, 160],
          [-20, 5, 200], [12, 18, 170]]"
sweep() {  # $1 = folder, the rest: overrides
  local dir=$1; shift
  "$stylet" sweep "$base" --out "$out/$dir" --set outputs.plots=false --vary "reference.target_mm=$targets" "$@" \
    > /dev/null 2> "$out/$dir.log" || { cat "$out/$dir.log" >&2; exit 1; }
}
sweep tension "$@"
sweep virtual --set controller.input_space=virtual --set controller.horizon=5 \
  --set "controller.position_weight=[100, 100, 200]" "$@"
# sweep.csv: column 3 is final_error_mm; the target is the quoted field after wall_time_s.
printf '%-18s %22s %22s\n' "target [mm]" "tension-aware, N 20" "virtual (paper), N 5"
awk -F, 'NR == FNR { if (FNR > 1) tension[FNR] = $3; next }
  FNR > 1 { match($0, /"\[[^]]*\]"/); target = substr($0, RSTART + 1, RLENGTH - 2)
            printf "%-18s %22.3f %22.3f\n", target, tension[FNR], $3 }' "$out/tension/sweep.csv" "$out/virtual/sweep.csv"
