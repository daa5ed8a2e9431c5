#!/usr/bin/env bash
# make results: every scenario file in direct mode: build/results/forearm-force.{json,csv,svg}
# (§4.3.2), build/results/wall-push-mujoco.json (§6.4.4), build/results/scenario-NAME.json (the others);
# then forearm-force and wall-push over vcan (the hil tests, about 8 min): build/results/forearm-force-hil.json,
# build/results/wall-push-hil.json (+ -truth.csv, -force.svg, -com.svg), switch-support-hil.json; and calibrate-skin over vcan:
# build/results/calibrate-skin-hil.json (+ -table.json).
set -euo pipefail
build=${1:?usage: scenarios.sh BUILD_DIR OUT_DIR}
out=${2:?usage: scenarios.sh BUILD_DIR OUT_DIR}
mkdir -p "$out"
# Every scenario file in direct mode (host/sim/scenarios/*.yaml): RESULTS.json each, its bounds checked.
for f in "$(dirname "$0")"/../../host/sim/scenarios/*.yaml; do
  "$build/host/sim/skinwbc-scenario" "$f" --out "$out"
done
if command -v linux.uml > /dev/null; then
  echo "forearm-force over vcan (User-Mode Linux bench, 2 runs of about 2.5 min) ..."
  ctest --test-dir "$build" -R '^hil_scenario_forearm_force' --output-on-failure | grep -E 'forearm-force (skin|no_skin)|Passed|Failed|wrote' || true
  hil="$build/../results/forearm-force-hil.json"  # where the tests write (SKINWBC_RESULTS)
  [ -f "$hil" ] || { echo "scenarios.sh: the hil runs wrote no forearm-force-hil.json" >&2; exit 1; }
  [ "$(cd "$(dirname "$hil")" && pwd)" = "$(cd "$out" && pwd)" ] || cp "$hil" "$out/"
  echo "wrote $out/forearm-force-hil.json: $(cat "$out/forearm-force-hil.json")"
  echo "wall-push over vcan (about 2.5 min) ..."
  ctest --test-dir "$build" -R '^hil_scenario_wall_push$' --output-on-failure | grep -E 'wall-push over|Passed|Failed|wrote' || true
  wp="$build/../results/wall-push-hil.json"
  [ -f "$wp" ] || { echo "scenarios.sh: the hil run wrote no wall-push-hil.json" >&2; exit 1; }
  [ "$(cd "$(dirname "$wp")" && pwd)" = "$(cd "$out" && pwd)" ] || cp "$build/../results"/wall-push-hil* "$out/"
  echo "wrote $out/wall-push-hil.json: $(cat "$out/wall-push-hil.json")"
  echo "switch-support over vcan (about 3 min) ..."
  ctest --test-dir "$build" -R '^hil_scenario_switch_support$' --output-on-failure | grep -E 'switch-support over|Passed|Failed|wrote' || true
  ss="$build/../results/switch-support-hil.json"
  [ -f "$ss" ] || { echo "scenarios.sh: the hil run wrote no switch-support-hil.json" >&2; exit 1; }
  [ "$(cd "$(dirname "$ss")" && pwd)" = "$(cd "$out" && pwd)" ] || cp "$build/../results"/switch-support-hil* "$out/"
  echo "calibrate-skin over vcan (about 2 min) ..."
  ctest --test-dir "$build" -R '^hil_scenario_calibrate_skin$' --output-on-failure | grep -E 'hil \(|direct \(|thesis|Passed|Failed|wrote' || true
  cs="$build/../results/calibrate-skin-hil.json"
  [ -f "$cs" ] || { echo "scenarios.sh: the hil run wrote no calibrate-skin-hil.json" >&2; exit 1; }
  [ "$(cd "$(dirname "$cs")" && pwd)" = "$(cd "$out" && pwd)" ] || cp "$build/../results"/calibrate-skin-hil* "$out/"
else
  echo "scenarios.sh: linux.uml not found: forearm-force-hil.json not made (toolchain/install-deps installs it)" >&2
fi
