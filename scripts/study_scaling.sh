#!/usr/bin/env bash
# Measures what `stylet study run` costs beyond the runs themselves, on this machine:
#   1. per-run overhead (process start, plugin load, scenario load, run folder, summary): a study of 1-step
#      runs at -j 1, its wall time per run minus the runs' own wall_time_s;
#   2. the speed-up of -j 2 over -j 1 on the robustness study's first samples (multibody closed loops);
#   3. the study host's peak memory (/usr/bin/time) with 200 and with 2000 runs: flat, not growing per run.
# Usage: scripts/study_scaling.sh [--samples N]   (robustness samples for the speed-up, default 40)
set -euo pipefail
cd "$(dirname "$0")/.."
stylet=${STYLET:-$PWD/build/bin/stylet}
samples=40
case "${1:-}" in
  --samples) samples=$2 ;;
  "") ;;
  *) echo "usage: scripts/study_scaling.sh [--samples N]" >&2; exit 2 ;;
esac
work=$(mktemp -d /tmp/stylet_study_scaling.XXXXXX)
trap 'rm -rf "$work"' EXIT

seconds() { date +%s.%N; }
# Mean of a runs' own wall_time_s over a study folder.
mean_run_wall() {
  find "$1/runs" -name summary.json -print0 | xargs -0 grep -h '"wall_time_s"' |
    awk -F: '{ gsub(/[ ,]/, "", $2); s += $2; n++ } END { printf "%.6f", s / n }'
}

cat > "$work/tiny.yaml" <<'YAML'
steps: 1
reference: {type: fixed, target_mm: [0, 0, 10]}
YAML
tiny_study() {  # a study of $1 one-step runs
  printf 'format: stylet-study/1\nscenarios: [tiny.yaml]\nfactors:\n  - {key: reference.target_mm, distribution: choice, choices: [[0, 0, 10]]}\nsampling: {samples: %s}\n' "$1" > "$work/tiny_$1.yaml"
}

tiny_study 200
start=$(seconds)
"$stylet" study run "$work/tiny_200.yaml" -j 1 --out "$work/tiny_j1" > /dev/null 2>&1
end=$(seconds)
per_run=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.6f", (b - a) / 200 }')
inside=$(mean_run_wall "$work/tiny_j1")
printf 'per-run overhead (200 one-step runs, -j 1): %.1f ms per run, of which the run itself %.1f ms: overhead %.1f ms\n' \
  "$(awk -v x="$per_run" 'BEGIN { print x * 1000 }')" "$(awk -v x="$inside" 'BEGIN { print x * 1000 }')" \
  "$(awk -v x="$per_run" -v y="$inside" 'BEGIN { print (x - y) * 1000 }')"

sed "s/samples: 1000/samples: $samples/; s|\.\./multibody/|$PWD/scenarios/multibody/|" \
  scenarios/studies/robustness.yaml > "$work/robustness.yaml"
declare -A wall
for jobs in 1 2; do
  start=$(seconds)
  "$stylet" study run "$work/robustness.yaml" -j "$jobs" --out "$work/robustness_j$jobs" > /dev/null 2>&1 || true
  end=$(seconds)
  wall[$jobs]=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }')
done
cmp -s "$work/robustness_j1/runs.csv" "$work/robustness_j2/runs.csv" && same=identical || same=DIFFERENT
printf 'robustness study, %s runs: -j 1 %s s, -j 2 %s s: speed-up %.2fx; runs.csv %s\n' "$samples" "${wall[1]}" \
  "${wall[2]}" "$(awk -v a="${wall[1]}" -v b="${wall[2]}" 'BEGIN { print a / b }')" "$same"

tiny_study 2000
for runs in 200 2000; do
  status=0
  /usr/bin/time -f %M -o "$work/memory_$runs.peak_kB" "$stylet" study run "$work/tiny_$runs.yaml" -j 2 \
    --out "$work/memory_$runs" > "$work/memory_$runs.log" 2>&1 || status=$?
  printf 'study host peak memory with %s runs: %s kB (exit %s)\n' "$runs" "$(tail -1 "$work/memory_$runs.peak_kB")" "$status"
done
