#!/usr/bin/env bash
# Tissue as a parameter study: the multibody stylet over Young's modulus E, from a soft, prostate-like tissue to
# the paper's phantom. At each E: `stylet calibrate` on 1-7 N (c, R^2, how far kappa = c tau holds), the 7 N path's
# curvature over its first and second halves (the paper's model assumes one constant curvature), and the closed
# loops with `stylet sweep` over E x calibration file: with c calibrated at that E (matched) and with the
# phantom's c (a controller that does not know the tissue). Prints a table (also OUT/tissue_study.txt); the
# calibrations and sweeps stay under OUT.
# Usage: scripts/tissue_study.sh [--out DIR] [--levels "0.02 0.05 0.1 0.19"] [--set key=value ...]
set -euo pipefail
cd "$(dirname "$0")/.."
stylet=${STYLET:-build/bin/stylet}
out=results/tissue
levels="0.02 0.05 0.1 0.19"
extra=()
while (($#)); do
  case $1 in
    --out) out=$2; shift 2 ;;
    --levels) levels=$2; shift 2 ;;
    --set) extra+=(--set "$2"); shift 2 ;;
    *) echo "unknown argument: $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$out/calibration"
read -r -a moduli <<< "$levels"
phantom=${moduli[-1]}

# Curvature of the circle through three points (x y z each), 1/mm.
three_point_curvature='
  function curvature(ax, ay, az, bx, by, bz, cx, cy, cz,    ux, uy, uz, vx, vy, vz, wx, wy, wz, cross, a, b, c) {
    ux = bx - ax; uy = by - ay; uz = bz - az; vx = cx - bx; vy = cy - by; vz = cz - bz
    wx = cx - ax; wy = cy - ay; wz = cz - az
    cross = sqrt((uy * vz - uz * vy) ^ 2 + (uz * vx - ux * vz) ^ 2 + (ux * vy - uy * vx) ^ 2)
    a = sqrt(ux ^ 2 + uy ^ 2 + uz ^ 2); b = sqrt(vx ^ 2 + vy ^ 2 + vz ^ 2); c = sqrt(wx ^ 2 + wy ^ 2 + wz ^ 2)
    return 2 * cross / (a * b * c)
  }'

calibrations=()
for e in "${moduli[@]}"; do
  dir="$out/calibration/E_$e"
  "$stylet" calibrate scenarios/multibody/calibration.yaml --out "$dir" \
    --set "plant.tissue.young_modulus_N_mm2=$e" --set 'calibration.tension_levels_N=[1, 2, 3, 4, 5, 6, 7]' \
    "${extra[@]}" > "$dir.log" 2>&1 || { cat "$dir.log" >&2; exit 1; }
  calibrations+=("$(realpath "$dir/calibration.yaml")")
done

list() {  # a YAML list of the arguments
  local IFS=,
  echo "[$*]"
}
for scenario in closed_loop_moving_target closed_loop_fixed_target_plus_y; do
  "$stylet" sweep "scenarios/multibody/$scenario.yaml" --out "$out/$scenario" --set outputs.plots=false \
    --vary "plant.tissue.young_modulus_N_mm2=$(list "${moduli[@]}")" \
    --vary "controller.mapping.calibration_file=$(list "${calibrations[@]}")" "${extra[@]}" \
    > "$out/$scenario.log" 2>&1 || { cat "$out/$scenario.log" >&2; exit 1; }
done

{
  printf '%-8s %11s %9s %10s %17s %13s   %-26s %-26s\n' "E_N/mm2" "c_1/(mm_N)" "R^2" "linear_to" \
    "kappa_2nd/1st_7N" "circle_rms_mm" "moving: final/max mm" "fixed +y: final mm"
  printf '%-8s %11s %9s %10s %17s %13s   %-26s %-26s\n' "" "" "" "" "" "" "matched c | phantom c" \
    "matched c | phantom c"
  for i in "${!moduli[@]}"; do
    e=${moduli[$i]}
    dir="$out/calibration/E_$e"
    read -r c r2 linear < <(awk '/curvature_per_tension_per_mm_N:/ {
        print $3, $6, $(NF - 1); exit }' "$dir/calibration.yaml" | tr -d ',')
    rms=$(awk -F, '$1 == 1 && $2 == 7 { print $6 }' "$dir/curvature_fits.csv")
    # The 7 N path of tendon 1: a circle through its first, middle and last points of each half.
    ratio=$(awk -F, "$three_point_curvature"'
      $1 == 1 && $2 == 7 { n++; x[n] = $3; y[n] = $4; z[n] = $5 }
      END {
        m = int((n + 1) / 2); q1 = int((1 + m) / 2); q3 = int((m + n) / 2)
        k1 = curvature(x[1], y[1], z[1], x[q1], y[q1], z[q1], x[m], y[m], z[m])
        k2 = curvature(x[m], y[m], z[m], x[q3], y[q3], z[q3], x[n], y[n], z[n])
        printf "%.2f (%.2e->%.2e)", k2 / k1, k1, k2
      }' "$dir/paths.csv")
    cells=()
    for scenario in closed_loop_moving_target closed_loop_fixed_target_plus_y; do
      # sweep.csv: run, status, final, rms, max, ..., then the two varied keys (E, calibration file).
      cells+=("$(awk -F, -v e="$e" -v matched="${calibrations[$i]}" -v phantom="${calibrations[-1]}" '
        FNR > 1 && $12 == e {
          value = $2 != "ok" ? $2 : (scenario ~ /moving/ ? sprintf("%.3f/%.3f", $3, $5) : sprintf("%.3f", $3))
          if ($13 == matched) m = value
          if ($13 == phantom) p = value
        }
        END { printf "%s | %s", m, p }' scenario="$scenario" "$out/$scenario/sweep.csv")")
    done
    printf '%-8s %11s %9s %10s %17s %13s   %-26s %-26s\n' "$e" "$c" "$r2" "$linear" "${ratio%% *}" "$rms" \
      "${cells[0]}" "${cells[1]}"
  done
  echo "kappa_2nd/1st_7N: the 7 N path's curvature over the second half of the 150 mm insertion over the first's"
  echo "(constant curvature: 1); circle_rms_mm: the constant-curvature fit's residual at 7 N. phantom c: E = $phantom."
} | tee "$out/tissue_study.txt"
echo "calibrations and sweeps in $out (calibration/, closed_loop_*/)"
