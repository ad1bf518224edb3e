#!/usr/bin/env bash
# Directional-asymmetry sweep: the bench-condition scenario (scenarios/multibody/asymmetry/
# bench_target_plus_y_shared_c.yaml: Ts 1 s, paper MPC, tendon 1 channel offset) over targets in both bending
# directions, once with one shared c and once with the per-tendon calibration. Prints final errors [mm] and how
# much of the bending tendons' 7 N reach the single arc to each target needs (over 100 %: unreachable by one arc).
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
# The curvature of the single arc to the target, against what the bending tendon(s) reach at 7 N: tendon 1 alone
# toward +y, tendons 2 and 3 together toward -y (c_2 / 2 + c_3 / 2 per newton each), from the per-tendon file.
reach() {
  python3 - "$per_tendon" "$1" "$2" <<'PY'
import re, sys
c = [float(v) for v in re.findall(r"curvature_per_tension_per_mm_N:\s*([0-9.eE+-]+)", open(sys.argv[1]).read())]
y, z = float(sys.argv[2]), float(sys.argv[3])
needed = 2 * abs(y) / (y * y + z * z)
limit = 7 * (c[0] if y > 0 else 0.5 * (c[1] + c[2]))
print(f"{100 * needed / limit:.0f}%")
PY
}
printf '%-9s %-9s %14s %16s %16s\n' "lateral" "depth" "arc/reach" "shared c" "per-tendon c"
for target in "6 100" "8 120" "10 120" "10 110" "9 100" "10 100" "12 110" "20 120"; do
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
    printf '%-9s %-9s %14s %16s %16s\n' "y=$y" "z=$depth" "$(reach "$y" "$depth")" "${row[0]}" "${row[1]}"
  done
done
