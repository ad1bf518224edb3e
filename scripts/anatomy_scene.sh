#!/usr/bin/env bash
# One clinical scene end to end (docs/anatomy.md): `stylet plan` over the template's holes, then from the
# chosen hole a straight insertion (open loop, no tension), the MPC steering straight at the target without
# its clearance constraints, and the constrained MPC along the planned path (a margin crossed stops a run
# at the host's guard: the guard and the constraints are off for the first two so that the summary shows
# the crossing); one line each with the
# smallest clearance per organ (summary.json) and the final error.
#   bash scripts/anatomy_scene.sh SCENARIO [--out DIR] [--buffer MM] [--set key=value ...]
set -euo pipefail
cd "$(dirname "$0")/.."
scenario=$1
shift
name=$(basename "$scenario" .yaml)
out=results/anatomy/$name
sets=()
plan_options=()
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=$2; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    --buffer) plan_options+=(--buffer "$2"); shift 2 ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
stylet=build/bin/stylet
rm -rf "$out"
mkdir -p "$out"
status=0
$stylet plan "$scenario" "${sets[@]}" "${plan_options[@]}" --out "$out/plan" || status=$?
if [ $status -ne 0 ]; then
  echo "no hole reaches the target (stylet plan exit $status)"
  exit $status
fi
hole=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['chosen_hole'])" "$out/plan/plan.json")
depth=$(python3 -c "
import json,sys; d=json.load(open(sys.argv[1])); print([h for h in d['holes'] if h['hole']==d['chosen_hole']][0]['insertion_length_mm'])" "$out/plan/plan.json")
# A straight insertion to the planned depth: the target straight ahead of the hole, every tendon slack.
$stylet run "$scenario" "${sets[@]}" --set anatomy.template.hole="$hole" --set reference.type=fixed \
  --set "reference.target_mm=[0, 0, $depth]" --set controller.keep_clearance=false --set safety.stop_before_organ_margin=false --set name=straight --out "$out/straight" > /dev/null || true
$stylet run "$scenario" "${sets[@]}" --set anatomy.template.hole="$hole" --set controller.keep_clearance=false \
  --set safety.stop_before_organ_margin=false --set name=unconstrained --out "$out/unconstrained" > /dev/null || true
$stylet run "$out/plan/planned.yaml" --set name=planned --out "$out/planned" > /dev/null || true
python3 - "$out" "$hole" <<'PY'
import json, sys
out, hole = sys.argv[1], sys.argv[2]
plan = json.load(open(f"{out}/plan/plan.json"))
chosen = [h for h in plan["holes"] if h["hole"] == hole][0]
organs = list(chosen["organs"])
print(f"hole {hole}: " + ", ".join(f"{o} margin {chosen['organs'][o]['margin_mm']:g} mm" for o in organs))
print(f"{'run':<14} {'state':<9} {'final_err_mm':>12} " + " ".join(f"{o + '_mm':>14}" for o in organs))
print(f"{'plan':<14} {'-':<9} {chosen['predicted_final_error_mm']:>12.3f} " +
      " ".join(f"{chosen['organs'][o]['predicted_clearance_mm']:>14.3f}" for o in organs))
for run in ["straight", "unconstrained", "planned"]:
    s = json.load(open(f"{out}/{run}/summary.json"))
    a = s["anatomy"]["organs"]
    error = s["final_error_mm"]
    print(f"{run:<14} {s['state']:<9} {('-' if error is None else f'{error:.3f}'):>12} " +
          " ".join(f"{a[o]['min_clearance_mm']:>13.3f}{'!' if a[o]['violated'] else ' '}" for o in organs))
print("! the organ's margin was crossed")
PY
