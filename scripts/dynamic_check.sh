#!/usr/bin/env bash
# The quasi-static multibody plant against the same stylet integrated with inertia by Simbody
# (plant.multibody.formulation: dynamic): a scenario run in both formulations, the dynamic one at each mass
# scale; prints the largest and the final tip difference between them and each run's real-time factor (also in
# OUT/dynamic_check.txt). Closed loops compare the two closed loops, each with its own plant.
# Usage: scripts/dynamic_check.sh [scenario.yaml] [--out DIR] [--scales "10000 100 1"] [--set key=value ...]
set -euo pipefail
cd "$(dirname "$0")/.."
stylet=${STYLET:-build/bin/stylet}
scenario=scenarios/multibody/default_insertion.yaml
if (($#)) && [[ $1 != --* ]]; then scenario=$1; shift; fi
out=results/dynamic_check/$(basename "$scenario" .yaml)
scales="10000 100 1"
extra=()
while (($#)); do
  case $1 in
    --out) out=$2; shift 2 ;;
    --scales) scales=$2; shift 2 ;;
    --set) extra+=(--set "$2"); shift 2 ;;
    *) echo "unknown argument: $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"
run() {  # folder, then overrides
  local dir=$1
  shift
  "$stylet" run "$scenario" --out "$dir" --set outputs.plots=false "$@" "${extra[@]}" > "$dir.log" 2>&1 ||
    { cat "$dir.log" >&2; exit 1; }
}
run "$out/quasi_static"
for scale in $scales; do
  run "$out/dynamic_$scale" --set plant.multibody.formulation=dynamic --set "plant.dynamics.mass_scale=$scale"
done
rtf() { awk -F: '/"real_time_factor"/ { gsub(/[ ,]/, "", $2); printf "%.3g", $2 }' "$1/summary.json"; }
{
  echo "scenario: $scenario ${extra[*]}"
  printf '%-24s %18s %18s %14s\n' "formulation" "max tip diff mm" "final tip diff mm" "real time x"
  printf '%-24s %18s %18s %14s\n' "quasi-static" "-" "-" "$(rtf "$out/quasi_static")"
  for scale in $scales; do
    # log.csv columns 3-5: the tip; the same steps in both runs.
    read -r max final < <(awk -F, 'NR == FNR { if (FNR > 1) { x[FNR] = $3; y[FNR] = $4; z[FNR] = $5 }; next }
      FNR > 1 { d = sqrt(($3 - x[FNR]) ^ 2 + ($4 - y[FNR]) ^ 2 + ($5 - z[FNR]) ^ 2); if (d > m) m = d; last = d }
      END { printf "%.6f %.6f\n", m, last }' "$out/quasi_static/log.csv" "$out/dynamic_$scale/log.csv")
    printf '%-24s %18s %18s %14s\n' "dynamic, mass x $scale" "$max" "$final" "$(rtf "$out/dynamic_$scale")"
  done
} | tee "$out/dynamic_check.txt"
