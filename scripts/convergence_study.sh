#!/usr/bin/env bash
# Convergence study of the multibody plant: runs a scenario (default: the default insertion) once as given and
# once with each numerical setting tightened, and prints how far the final tip moved. Extra arguments are
# passed to every run (e.g. --set 'open_loop.profile=[[0, 20, 7, 0, 0]]').
# Usage: scripts/convergence_study.sh [scenario.yaml] [--set key=value ...]
set -euo pipefail
cd "$(dirname "$0")/.."
scenario=scenarios/multibody/default_insertion.yaml
if (($#)) && [[ $1 != --* ]]; then scenario=$1; shift; fi
stylet=build/bin/stylet
out=$(mktemp -d /tmp/stylet_convergence.XXXXXX)
trap 'rm -rf "$out"' EXIT
refinements=(
  "baseline|"
  "increment 0.5 -> 0.25 mm|--set plant.solver.max_increment_mm=0.25"
  "increment 0.5 -> 0.125 mm|--set plant.solver.max_increment_mm=0.125"
  "tissue stations per link 2 -> 4|--set plant.solver.samples_per_link=4"
  "Newton tolerance 1e-8 -> 1e-11 rad|--set plant.solver.angle_tolerance_rad=1e-11"
  "shaft links 24 x 10 mm -> 48 x 5 mm|--set plant.stylet.shaft_link_count=48 --set plant.stylet.shaft_link_length_mm=5"
  "tip penalty 2000 -> 20000 N/mm|--set plant.tissue.tip_lateral_stiffness_N_per_mm=20000"
  "guide stiffness 20 -> 200 N/mm^2|--set plant.tissue.guide_stiffness_N_per_mm2=200"
  "all of the above at once|--set plant.solver.max_increment_mm=0.125 --set plant.solver.samples_per_link=4 --set plant.solver.angle_tolerance_rad=1e-11 --set plant.stylet.shaft_link_count=48 --set plant.stylet.shaft_link_length_mm=5 --set plant.tissue.tip_lateral_stiffness_N_per_mm=20000 --set plant.tissue.guide_stiffness_N_per_mm2=200"
)
printf '%-40s %32s %12s %10s\n' "setting" "final tip [mm]" "change_mm" "wall_s"
for i in "${!refinements[@]}"; do
  name=${refinements[$i]%%|*}
  read -r -a args <<< "${refinements[$i]#*|}"
  # A sweep with no --vary is one run; its sweep.csv row has the final tip (columns 6-8) and wall time (11).
  "$stylet" sweep "$scenario" --out "$out/$i" --set outputs.plots=false "${args[@]}" "$@" > /dev/null 2>&1 || true
  if [[ ! -f $out/$i/sweep.csv ]]; then echo "$name: the run did not start (stylet sweep $scenario ${args[*]})"; continue; fi
  awk -F, -v name="$name" 'NR == FNR { if (FNR == 2) { x = $6; y = $7; z = $8 } next }
    FNR == 2 {
      if ($2 != "ok") { printf "%-40s FAILED: %s\n", name, $NF; exit }
      d = sqrt(($6 - x) ^ 2 + ($7 - y) ^ 2 + ($8 - z) ^ 2)
      printf "%-40s (%9.4f, %9.4f, %9.4f) %12.4f %10.2f\n", name, $6, $7, $8, d, $11 }' \
    "$out/0/sweep.csv" "$out/$i/sweep.csv"
done
