#!/usr/bin/env bash
# Runs a bench scenario against the bench emulator: starts `stylet emulate` on a pseudo-terminal (or on a
# loopback TCP port for scenarios with plant.connection: tcp), runs the scenario through the bench driver
# on it, stops the emulator and keeps its state log (emulator.csv) and events (emulator.log) in the run folder.
#   scripts/run_on_emulator.sh SCENARIO [--out DIR] [--fault KIND@TIME...] [--set key=value...]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
stylet="${STYLET:-$here/build/bin/stylet}"
scenario="${1:?usage: run_on_emulator.sh SCENARIO [--out DIR] [--fault SPEC]... [--set key=value]...}"
shift
out="results/bench/$(basename "$scenario" .yaml)"
emulator_args=()
run_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --fault) emulator_args+=(--fault "$2"); shift 2 ;;
    --set) run_args+=(--set "$2"); emulator_args+=(--set "$2"); shift 2 ;;  # the same scenario for both
    *) echo "run_on_emulator.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
work="$(mktemp -d /tmp/stylet_emulator.XXXXXX)"
cleanup() {
  if [ -n "${emulator_pid:-}" ] && kill -0 "$emulator_pid" 2>/dev/null; then
    kill -TERM "$emulator_pid" 2>/dev/null || true
    wait "$emulator_pid" 2>/dev/null || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT

if grep -Eq '^\s*connection:\s*tcp' "$scenario"; then
  mode=(--tcp 0)
else
  mode=(--pty)
fi
"$stylet" emulate "$scenario" "${mode[@]}" --log "$work/emulator.csv" "${emulator_args[@]}" \
  >"$work/emulator.out" 2>"$work/emulator.log" &
emulator_pid=$!
for _ in $(seq 1 100); do
  [ -s "$work/emulator.out" ] && break
  kill -0 "$emulator_pid" 2>/dev/null || { cat "$work/emulator.log" >&2; exit 2; }
  sleep 0.1
done
endpoint="$(head -n1 "$work/emulator.out")"
case "$endpoint" in
  device:*) run_args+=(--set "plant.device=${endpoint#device: }") ;;
  tcp:*) run_args+=(--set "plant.port=${endpoint##*:}") ;;
  *) echo "run_on_emulator.sh: the emulator did not start" >&2; cat "$work/emulator.log" >&2; exit 2 ;;
esac
status=0
"$stylet" run "$scenario" --out "$out" "${run_args[@]}" || status=$?
kill -TERM "$emulator_pid" 2>/dev/null || true
wait "$emulator_pid" 2>/dev/null || true
emulator_pid=""
if [ -d "$out" ]; then
  cp "$work/emulator.csv" "$out/emulator.csv" 2>/dev/null || true
  cp "$work/emulator.log" "$out/emulator.log" 2>/dev/null || true
fi
exit "$status"
