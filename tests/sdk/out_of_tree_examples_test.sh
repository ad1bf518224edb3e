#!/usr/bin/env bash
# Installs stylet into a temporary prefix, builds examples/minimal_controller and examples/minimal_driver out
# of tree against the installed package alone, and runs shipped scenarios with them by name and by path,
# with their keys validated, documented by `stylet schema` and shown by `stylet plugins`.
# Usage: out_of_tree_examples_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
source=$2
work=$(mktemp -d /tmp/stylet_sdk_test.XXXXXX)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
check() {  # check NAME COMMAND...: counts and reports one assertion
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $name"; fi
}

cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
for example in minimal_controller minimal_driver; do
  # A copy outside the source tree: nothing of the project is reachable but the installed package.
  cp -r "$source/examples/$example" "$work/$example-src"
  cmake -S "$work/$example-src" -B "$work/$example" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
    > "$work/$example.configure.log"
  cmake --build "$work/$example" > "$work/$example.build.log"
done
stylet=$work/prefix/bin/stylet
export STYLET_PLUGIN_PATH=$work/minimal_controller:$work/minimal_driver
controller_so=$work/minimal_controller/libstylet_controller_minimal_controller.so
driver_so=$work/minimal_driver/libstylet_driver_minimal_driver.so
check "the controller was built out of tree" test -f "$controller_so"
check "the driver was built out of tree" test -f "$driver_so"

final_error() { sed -n 's/.*"final_error_mm": \([0-9.e+-]*\).*/\1/p' "$1/summary.json"; }
below() { awk -v x="$1" -v limit="$2" 'BEGIN { exit !(x != "" && x + 0 < limit + 0) }'; }
run_ok() {  # run_ok OUT SCENARIO ARGS...: the run exits 0 and ends within 1 mm of the target
  local out=$1
  shift
  "$stylet" run "$@" --out "$out" --set outputs.plots=false > "$out.log" 2>&1 && below "$(final_error "$out")" 1.0
}
cd "$source"
check "example controller by name" run_ok "$work/c_name" scenarios/examples/minimal_controller_fixed_target.yaml
check "example controller by path" run_ok "$work/c_path" scenarios/examples/minimal_controller_fixed_target.yaml \
  --set "controller.plugin=$controller_so"
check "example driver by name" run_ok "$work/d_name" scenarios/examples/minimal_driver_fixed_target.yaml
check "example driver by path" run_ok "$work/d_path" scenarios/examples/minimal_driver_fixed_target.yaml \
  --set "plant.driver=$driver_so"
check "the run used the out-of-tree plugin" grep -q "$work/minimal_controller/libstylet_controller_minimal_controller.so" \
  "$work/c_name/summary.json"

# Keys are validated against what the plugin declares, with the key and the expectation.
set +e
"$stylet" validate scenarios/examples/minimal_controller_fixed_target.yaml --set controller.steering_gain_per_s=-1 \
  > "$work/bad.log" 2>&1
status=$?
"$stylet" validate scenarios/examples/minimal_driver_fixed_target.yaml --set "plant.driver=$driver_so" \
  --set plant.actuator_gain=5 > "$work/bad_path.log" 2>&1
status_path=$?
set -e
check "a bad key exits 2" test "$status" -eq 2
check "a bad key is named" grep -q "controller.steering_gain_per_s: expected a finite number > 0 and <= 100" "$work/bad.log"
check "a bad key of a plugin given by path exits 2" test "$status_path" -eq 2
check "a bad key of a plugin given by path is named" grep -q "plant.actuator_gain: expected a finite number > 0 and <= 2" \
  "$work/bad_path.log"

"$stylet" schema > "$work/schema.md"
check "schema documents the controller's keys" grep -q '`controller.steering_gain_per_s`.*Only with controller.plugin: minimal_controller' "$work/schema.md"
check "schema documents the driver's keys" grep -q '`plant.actuator_gain`.*Only with plant.driver: minimal_driver' "$work/schema.md"
"$stylet" plugins > "$work/plugins.txt"
check "plugins lists the controller from its out-of-tree folder" grep -q "controller  minimal_controller 1.0.0  $controller_so" "$work/plugins.txt"
check "plugins shows the driver's keys" grep -q "plant.actuator_gain: a finite number > 0 and <= 2, default 0.8" "$work/plugins.txt"

echo "$passed passed, $failed failed"
test "$failed" -eq 0
