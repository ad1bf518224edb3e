#!/usr/bin/env bash
# Convergence study of the multibody plant, one discretisation parameter at a time: the scenario (default: the
# default insertion) at the default value and at successive refinements by a constant ratio, all else at its
# default. For each parameter it prints the final tip at every level, the changes between levels, the observed
# order of convergence p = log(d1 / d2) / log(r) from each three consecutive levels, and the Richardson estimate
# of the default's error, d1 r^p / (r^p - 1) (d1: the change from the default to the first refinement). Extra
# arguments go to every run, e.g. --set 'open_loop.profile=[[0, 20, 7, 0, 0]]' for 7 N. Last, the parameters'
# signed estimates summed: the error of the default discretisation as a whole.
# Usage: scripts/convergence_study.sh [scenario.yaml] [--set key=value ...]
set -euo pipefail
cd "$(dirname "$0")/.."
scenario=scenarios/multibody/default_insertion.yaml
if (($#)) && [[ $1 != --* ]]; then scenario=$1; shift; fi
stylet=${STYLET:-build/bin/stylet}
out=$(mktemp -d /tmp/stylet_convergence.XXXXXX)
trap 'rm -rf "$out"' EXIT

# kind | name | ratio r | the settings of each level, separated by ';' (the first is the default). Kinds:
# discretisation (numerical resolution) and penalty (a stiff spring standing for a rigid guide or the uncut
# tissue at the tip: its limit is a different, rigid model, so it is reported apart).
parameters=(
  "discretisation|increment max_increment_mm 0.5 / 2^k|2|plant.solver.max_increment_mm=0.5;plant.solver.max_increment_mm=0.25;plant.solver.max_increment_mm=0.125;plant.solver.max_increment_mm=0.0625"
  "discretisation|shaft links 24 x 10 mm / 2^k|2|plant.stylet.shaft_link_count=24 plant.stylet.shaft_link_length_mm=10;plant.stylet.shaft_link_count=48 plant.stylet.shaft_link_length_mm=5;plant.stylet.shaft_link_count=96 plant.stylet.shaft_link_length_mm=2.5;plant.stylet.shaft_link_count=192 plant.stylet.shaft_link_length_mm=1.25"
  "discretisation|tissue stations per link 2 x 2^k|2|plant.solver.samples_per_link=2;plant.solver.samples_per_link=4;plant.solver.samples_per_link=8;plant.solver.samples_per_link=16"
  "discretisation|Newton tolerance 1e-8 rad / 100^k|100|plant.solver.angle_tolerance_rad=1e-8;plant.solver.angle_tolerance_rad=1e-10;plant.solver.angle_tolerance_rad=1e-12"
  "penalty|tip penalty 2000 N/mm x 2^k|2|plant.tissue.tip_lateral_stiffness_N_per_mm=2000;plant.tissue.tip_lateral_stiffness_N_per_mm=4000;plant.tissue.tip_lateral_stiffness_N_per_mm=8000"
  "penalty|guide stiffness 20 N/mm^2 x 2^k|2|plant.tissue.guide_stiffness_N_per_mm2=20;plant.tissue.guide_stiffness_N_per_mm2=40;plant.tissue.guide_stiffness_N_per_mm2=80"
)

# The final tip of one run: "x y z wall_s", or "FAILED reason".
final_tip() {
  local dir=$1
  shift
  local args=()
  for setting in "$@"; do args+=(--set "$setting"); done
  "$stylet" sweep "$scenario" --out "$dir" --set outputs.plots=false "${args[@]}" "${extra[@]}" > /dev/null 2>&1 || true
  if [[ ! -f $dir/sweep.csv ]]; then echo "FAILED the run did not start"; return; fi
  # A sweep without --vary is one run; its row has the state (2), the final tip (6-8) and the wall time (11).
  awk -F, 'FNR == 2 { if ($2 != "ok") print "FAILED " $NF; else print $6, $7, $8, $11 }' "$dir/sweep.csv"
}

extra=("$@")
echo "scenario: $scenario ${extra[*]}"
for p in "${!parameters[@]}"; do
  IFS='|' read -r kind name ratio levels <<< "${parameters[$p]}"
  IFS=';' read -r -a level_settings <<< "$levels"
  results=()
  for l in "${!level_settings[@]}"; do
    read -r -a settings <<< "${level_settings[$l]}"
    results+=("$(final_tip "$out/$p.$l" "${settings[@]}")")
  done
  printf '%s\n' "${results[@]}" | awk -v name="$name" -v kind="$kind" -v r="$ratio" '
    { if ($1 == "FAILED") failed = failed " level " NR - 1 ": " $0; x[NR] = $1; y[NR] = $2; z[NR] = $3; w[NR] = $4; n = NR }
    END {
      printf "\n%s (ratio %s)\n", name, r
      if (failed != "") { print "  " failed; exit }
      for (i = 1; i <= n; ++i) printf "  level %d: tip (%.4f, %.4f, %.4f) mm, %.2f s\n", i - 1, x[i], y[i], z[i], w[i]
      for (i = 1; i < n; ++i) d[i] = sqrt((x[i + 1] - x[i]) ^ 2 + (y[i + 1] - y[i]) ^ 2 + (z[i + 1] - z[i]) ^ 2)
      for (i = 1; i < n; ++i) printf "  change level %d -> %d: %.4f mm\n", i - 1, i, d[i]
      for (i = 1; i + 1 < n; ++i) {
        if (d[i + 1] <= 1e-6 || d[i] <= 1e-6) { printf "  order from levels %d-%d: changes at the solver tolerance\n", i - 1, i + 1; continue }
        p = log(d[i] / d[i + 1]) / log(r)
        printf "  order from levels %d-%d: p = %.2f\n", i - 1, i + 1, p
        if (i == 1) first_p = p
      }
      # Changes that turn back (successive changes pointing apart) do not converge: no order; the largest
      # distance of a refined level from the default bounds the error instead.
      oscillating = 0
      for (i = 1; i + 1 < n; ++i) {
        dot = (x[i + 1] - x[i]) * (x[i + 2] - x[i + 1]) + (y[i + 1] - y[i]) * (y[i + 2] - y[i + 1]) + (z[i + 1] - z[i]) * (z[i + 2] - z[i + 1])
        if (dot < 0 && d[i] > 1e-6 && d[i + 1] > 1e-6) oscillating = 1
      }
      # The signed estimate (the extrapolated tip minus the default), for the combined error below.
      if (oscillating) {
        far = 2
        for (i = 2; i <= n; ++i) if ((x[i] - x[1]) ^ 2 + (y[i] - y[1]) ^ 2 + (z[i] - z[1]) ^ 2 > (x[far] - x[1]) ^ 2 + (y[far] - y[1]) ^ 2 + (z[far] - z[1]) ^ 2) far = i
        ex = x[far] - x[1]; ey = y[far] - y[1]; ez = z[far] - z[1]
        printf "  oscillating, no order: the refined levels stay within %.4f mm of the default\n", sqrt(ex ^ 2 + ey ^ 2 + ez ^ 2)
      } else {
        factor = first_p > 0.1 ? r ^ first_p / (r ^ first_p - 1) : 1
        if (first_p > 0.1) printf "  Richardson error of the default: %.4f mm\n", d[1] * factor
        else if (n > 2) printf "  Richardson error of the default: not in the asymptotic range (change %.4f mm)\n", d[1]
        ex = (x[2] - x[1]) * factor; ey = (y[2] - y[1]) * factor; ez = (z[2] - z[1]) * factor
      }
      printf "%s|%s|%.6f %.6f %.6f\n", kind, name, ex, ey, ez >> vectors
    }' vectors="$out/vectors"
done

# The parameters' errors add as vectors (they may cancel, or not): their sum estimates the error of the default
# as a whole, the sum of their lengths bounds it; discretisation and penalties apart.
awk -F'|' '
  { split($3, e, " "); x[$1] += e[1]; y[$1] += e[2]; z[$1] += e[3]; bound[$1] += sqrt(e[1] ^ 2 + e[2] ^ 2 + e[3] ^ 2) }
  END {
    for (kind in x) {
      printf "\nall %s parameters: the estimated errors sum to (%.4f, %.4f, %.4f) mm, %.4f mm long; ", kind, x[kind], y[kind], z[kind], sqrt(x[kind] ^ 2 + y[kind] ^ 2 + z[kind] ^ 2)
      printf "the sum of their lengths is %.4f mm\n", bound[kind]
    }
  }' "$out/vectors"
