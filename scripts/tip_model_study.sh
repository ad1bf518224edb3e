#!/usr/bin/env bash
# What sets the direction the tip cuts in: the cutting line (the tip cuts along its heading) against the tip force
# balance (the cut leaves the heading by lateral tip force / k_phi, k_phi = factor x E) over the off-axis
# stiffness factor, each through the tissue study (scripts/tissue_study.sh) at a soft, prostate-like tissue and at
# the paper's phantom. Per model: c at the phantom (the paper measured 3.7e-4 1/(mm N)) and in soft tissue, the
# 7 N path's curvature growth (second half over first; 1 = constant curvature), and the closed loops' final
# errors with c calibrated at that E. Prints a table (also OUT/tip_model_study.txt).
# Usage: scripts/tip_model_study.sh [--out DIR] [--factors "1.69 16.9 169 1690"] [--set key=value ...]
set -euo pipefail
cd "$(dirname "$0")/.."
out=results/tip_model
factors="1.69 16.9 169 1690"
soft=0.02
phantom=0.19
extra=()
while (($#)); do
  case $1 in
    --out) out=$2; shift 2 ;;
    --factors) factors=$2; shift 2 ;;
    --set) extra+=(--set "$2"); shift 2 ;;
    *) echo "unknown argument: $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"

labels=(cutting_line)
settings=("plant.tissue.tip_model=cutting_line")
for f in $factors; do
  labels+=("force_balance_$f")
  settings+=("plant.tissue.tip_model=force_balance plant.tissue.tip_off_axis_stiffness_factor_mm2=$f")
done

for i in "${!labels[@]}"; do
  sets=("${extra[@]}")
  for s in ${settings[$i]}; do sets+=(--set "$s"); done
  bash scripts/tissue_study.sh --out "$out/${labels[$i]}" --levels "$soft $phantom" "${sets[@]}" \
    > "$out/${labels[$i]}.log" 2>&1 || { cat "$out/${labels[$i]}.log" >&2; exit 1; }
done

{
  printf '%-22s %9s %12s %12s %14s %14s   %-22s %-22s\n' "tip model" "k_phi" "c phantom" "c soft" \
    "kappa2/1 soft" "kappa2/1 phan" "fixed +y final mm" "moving final/max mm"
  printf '%-22s %9s %12s %12s %14s %14s   %-22s %-22s\n' "" "N/rad" "1/(mm N)" "1/(mm N)" "" "" \
    "soft | phantom" "soft | phantom"
  for i in "${!labels[@]}"; do
    table="$out/${labels[$i]}/tissue_study.txt"
    # tissue_study.txt: E, c, R^2, linear_to, kappa ratio, circle rms, moving matched, |, moving phantom-c,
    # fixed matched, |, fixed phantom-c.
    row() { awk -v e="$1" '$1 == e { print $2, $5, $7, $10 }' "$table"; }
    read -r c_soft ratio_soft moving_soft fixed_soft < <(row "$soft")
    read -r c_phantom ratio_phantom moving_phantom fixed_phantom < <(row "$phantom")
    factor=${labels[$i]#force_balance_}
    stiffness=$([[ ${labels[$i]} == cutting_line ]] && echo "rigid" || awk -v f="$factor" -v e="$phantom" \
      'BEGIN { printf "%.3g", f * e }')
    printf '%-22s %9s %12.4g %12.4g %14s %14s   %-22s %-22s\n' "${labels[$i]}" "$stiffness" "$c_phantom" \
      "$c_soft" "$ratio_soft" "$ratio_phantom" "$fixed_soft | $fixed_phantom" "$moving_soft | $moving_phantom"
  done
  echo "k_phi at the phantom (E = $phantom N/mm^2; it scales with E). The paper's phantom: c = 3.7e-4 1/(mm N)."
} | tee "$out/tip_model_study.txt"
echo "tissue studies per model in $out/<model>/"
