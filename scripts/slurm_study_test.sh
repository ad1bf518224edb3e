#!/usr/bin/env bash
# The cluster path against a real Slurm: starts a single-node Slurm on this machine (munged, slurmctld,
# slurmd: scripts/slurm/single_node_slurm.sh) in a network namespace of its own with only the loopback,
# submits a small study as a job array (`stylet study submit --slurm`), waits for it (`stylet study status`),
# and checks that its runs.csv equals a local `stylet study run -j 2` of the same study; then deletes one
# run and checks that submitting again runs only its shard, and that a third submission has nothing to do.
# Stops the daemons it started. Needs root (the daemons, unshare); exit 77 (skipped) without it.
# Usage: scripts/slurm_study_test.sh   (STYLET: the stylet executable, default build/bin/stylet)
set -euo pipefail
cd "$(dirname "$0")/.."
stylet=${STYLET:-$PWD/build/bin/stylet}

if [ "$(id -u)" != 0 ]; then
  echo "skipped: the single-node Slurm needs root (munged, slurmctld, slurmd, unshare --net)"
  exit 77
fi
if [ -z "${STYLET_SLURM_PRIVATE_NETWORK:-}" ]; then
  for program in sbatch slurmctld slurmd munged mungekey; do
    if ! command -v "$program" > /dev/null; then
      echo "slurm test: installing slurm-wlm and munge (apt-get)"
      DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=900 install -y -qq --no-install-recommends \
        slurm-wlm munge > /dev/null
      break
    fi
  done
  exec env STYLET_SLURM_PRIVATE_NETWORK=1 unshare --net bash "$0" "$@"
fi

source scripts/slurm/single_node_slurm.sh
slurm_private_network
work=$(mktemp -d /tmp/stylet_slurm_study.XXXXXX)
trap 'slurm_stop; rm -rf "$work"' EXIT
slurm_start "$work/slurm"

# The robustness study's factors on 12 Latin-hypercube samples of the multibody closed loop.
sed "s/samples: 1000/samples: 12/; s|\.\./multibody/|$PWD/scenarios/multibody/|" \
  scenarios/studies/robustness.yaml > "$work/study.yaml"

fail() {
  echo "slurm test: FAILED: $*" >&2
  "$stylet" study status "$work/cluster" >&2 || true
  tail -n 20 "$work"/cluster/slurm/*.log >&2 || true
  tail -n 20 "$work/slurm/slurmctld.log" >&2 || true
  exit 1
}

wait_for_study() {  # until every run has its result, at most 600 s
  local code
  for _ in $(seq 600); do
    code=0
    "$stylet" study status "$work/cluster" > "$work/status.txt" 2>&1 || code=$?
    case $code in
      0) return 0 ;;
      3) sleep 1 ;;
      *) cat "$work/status.txt" >&2; fail "study status exited $code with nothing left in the queue" ;;
    esac
  done
  fail "the job array did not end within 600 s"
}

"$stylet" study submit "$work/study.yaml" --slurm --out "$work/cluster" --runs-per-task 3 --max-parallel 2 \
  > "$work/submit1.txt" || fail "the first submission"
cat "$work/submit1.txt"
grep -q "4 of 4 array task(s)" "$work/submit1.txt" || fail "12 runs at 3 per task are not 4 tasks"
wait_for_study
cat "$work/status.txt"

"$stylet" study run "$work/study.yaml" -j 2 --out "$work/local" > "$work/local.log" 2>&1 || true
cmp "$work/cluster/runs.csv" "$work/local/runs.csv" || fail "the job array's runs.csv differs from the local one"
echo "slurm test: the job array's runs.csv equals the local -j 2 one ($(($(wc -l < "$work/local/runs.csv") - 1)) runs)"

# Run 7 lost (shard 2 of 4 holds runs 6 to 8): a second submission runs that shard alone.
rm -rf "$work/cluster/runs/0000/0000007"
"$stylet" study submit "$work/study.yaml" --slurm --out "$work/cluster" --runs-per-task 3 \
  > "$work/submit2.txt" || fail "the second submission"
cat "$work/submit2.txt"
grep -q "1 of 4 array task(s)" "$work/submit2.txt" || fail "the resubmission is not the one shard with the lost run"
wait_for_study
cmp "$work/cluster/runs.csv" "$work/local/runs.csv" || fail "after the resubmission runs.csv differs"
"$stylet" study submit "$work/study.yaml" --slurm --out "$work/cluster" --runs-per-task 3 > "$work/submit3.txt" ||
  fail "the third submission"
grep -q "nothing to submit" "$work/submit3.txt" || fail "a complete study was submitted again"
echo "slurm test: passed (job array, resubmission of the missing shard alone, nothing left to submit)"
