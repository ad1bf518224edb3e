#!/usr/bin/env bash
# Directional-asymmetry study: a closed-loop scenario on the asymmetric stylet (tendon 1 weaker) over mirrored
# planar targets, toward tendon 1 (+y, the weak tendon alone) and away from it (-y, tendons 2 and 3), each with
# one shared c and with the per-tendon calibration. Target (0, y, z): its single arc from the start needs a given
# fraction of the weak tendon's 7 N reach, 7 c_1 (c_1 from the per-tendon calibration file), at each depth z.
# Prints the mean final and RMS errors per calibration and direction, and at how many mirrored pairs the +y
# target ends farther off than its -y mirror (also in OUT/study.txt). Each sweep's runs and tables are kept
# under OUT/plus and OUT/minus.
# Usage: scripts/asymmetry_study.sh [--out DIR] [--scenario FILE] [--fractions "0.3 0.5"] [--set key=value ...]
set -euo pipefail
cd "$(dirname "$0")/.."
stylet=build/bin/stylet
out=results/asymmetry/study
scenario=scenarios/multibody/asymmetry/tracking_plus_y_shared_c.yaml
fractions="0.3 0.5 0.7 0.85"
depths="80 100 120 140 160"
extra=()
while (($#)); do
  case $1 in
    --out) out=$2; shift 2 ;;
    --scenario) scenario=$2; shift 2 ;;
    --fractions) fractions=$2; shift 2 ;;
    --set) extra+=(--set "$2"); shift 2 ;;
    *) echo "unknown argument: $1" >&2; exit 2 ;;
  esac
done
shared=$(realpath scenarios/multibody/calibrated/default_calibration.yaml)
per_tendon=$(realpath scenarios/multibody/asymmetry/per_tendon_calibration.yaml)
weak_c=$(awk '/curvature_per_tension_per_mm_N:/ { print $3; exit }' "$per_tendon")
# Lateral offset y whose arc from the origin along z, 2 y / (y^2 + z^2), is fraction * 7 c_1.
targets() {  # $1 = +1 or -1
  awk -v c="$weak_c" -v s="$1" -v fractions="$fractions" -v depths="$depths" 'BEGIN {
    nf = split(fractions, f, " "); nd = split(depths, d, " "); list = ""
    for (i = 1; i <= nd; ++i) for (j = 1; j <= nf; ++j) {
      k = f[j] * 7 * c; z = d[i]; disc = 1 - k * k * z * z
      if (disc < 0) continue  # no single arc from the start reaches that far sideways at this depth
      y = (1 - sqrt(disc)) / k
      list = list (list == "" ? "" : ", ") sprintf("[0, %.3f, %d]", s * y, z)
    }
    print "[" list "]" }'
}
for direction in plus minus; do
  sign=1; [[ $direction == minus ]] && sign=-1
  mkdir -p "$out/$direction"
  "$stylet" sweep "$scenario" --out "$out/$direction" --set outputs.plots=false "${extra[@]}" \
    --vary "reference.target_mm=$(targets $sign)" --vary "controller.mapping.calibration_file=[$shared, $per_tendon]" \
    > "$out/$direction/table.txt" || { echo "sweep $direction failed: see $out/$direction/table.txt" >&2; exit 1; }
done
{
# sweep_summary.csv: key,value,runs,stopped,mean_final,max_final,mean_rms,mean_max (paths hold no commas).
printf '%-14s %-24s %5s %14s %13s %12s\n' "calibration" "direction" "runs" "mean_final_mm" "max_final_mm" \
  "mean_rms_mm"
for calibration in "$shared" "$per_tendon"; do
  label="shared c"; [[ $calibration == "$per_tendon" ]] && label="per-tendon c"
  for direction in plus minus; do
    name="+y (tendon 1 alone)"; [[ $direction == minus ]] && name="-y (tendons 2 and 3)"
    awk -F, -v v="$calibration" -v label="$label" -v name="$name" \
      '$1 == "controller.mapping.calibration_file" && $2 == v {
         printf "%-14s %-24s %5d %14.3f %13.3f %12.3f\n", label, name, $3, $5, $6, $7 }' \
      "$out/$direction/sweep_summary.csv"
  done
done
# Rows alternate shared (odd runs) and per-tendon (even runs); row i of +y mirrors row i of -y.
awk -F, 'FNR == 1 { next }
  NR == FNR { final[FNR] = $3; rms[FNR] = $4; next }
  { c = (FNR % 2 == 0) ? "shared c" : "per-tendon c"; pairs[c]++
    if (final[FNR] > $3) worse_final[c]++
    if (rms[FNR] > $4) worse_rms[c]++ }
  END { for (c in pairs) printf "%-14s +y ends farther off than its -y mirror at %d of %d pairs (RMS error: %d of %d)\n",
          c, worse_final[c], pairs[c], worse_rms[c], pairs[c] }' "$out/plus/sweep.csv" "$out/minus/sweep.csv" | sort -r
} | tee "$out/study.txt"
