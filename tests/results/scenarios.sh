#!/usr/bin/env bash
# make results: every scenario file in direct mode (build/results/forearm-force.{json,csv,svg},
# wall-push-mujoco.json, scenario-NAME.json for the others), then the hil runs over vcan (User-Mode
# Linux, about 15 min): forearm-force-hil*.json (the feedforward pair and parallel),
# wall-push-hil.json (+ -truth.csv, -force.svg, -com.svg), switch-support-hil.json,
# icub-wall-push-mujoco-hil.json (iCub's Test 3; + -truth.csv, -force.svg, -com.svg),
# icub-balance-mujoco-hil.json (iCub's Test 1; + -truth.csv, -com.svg), icub-forearm-force-hil*.json
# (§4.3.2 on iCub's real patch: the feedforward pair),
# calibrate-skin-hil.json (+ -table.json). Each run writes into an empty directory of its own, and a
# failed run or check fails make results.
source "$(dirname "$0")/lib-results.sh"
build=${1:?usage: scenarios.sh BUILD_DIR OUT_DIR}
out=${2:?usage: scenarios.sh BUILD_DIR OUT_DIR}
S=$build/host/sim/skinwbc-scenario
mkdir -p "$out"
for f in "$(dirname "$0")"/../../host/sim/scenarios/*.yaml; do
  d=$(fresh)
  script_command="skinwbc-scenario $(basename "$f") --out DIR"
  "$S" "$f" --out "$d"
  stamp "$d/$("$S" "$f" --get results).json"
  cp "$d"/* "$out/"
  rm -rf "$d"
done
command -v linux.uml > /dev/null || { echo "FAIL scenarios.sh: linux.uml not found (toolchain/install-deps installs it): no hil results" >&2; exit 1; }
# hil SCENARIO FILES RUN...: the hil runs into one empty directory; then FILES must be there.
hil() {
  local scn=$1 files=$2 run d
  shift 2
  d=$(fresh)
  for run in "$@"; do
    echo "$scn over vcan, run $run ..."
    SKINWBC_RESULTS=$d "$S" "$scn" --mode hil --run "$run" > "$d/$run.log" 2>&1 || { tail -n 30 "$d/$run.log"; echo "FAIL $scn --mode hil --run $run" >&2; exit 1; }
    grep -E '^(ok|FAIL) ' "$d/$run.log" | tail -n 4
  done
  for f in $files; do [ -s "$d/$f" ] || { echo "FAIL $scn: the runs wrote no $f" >&2; exit 1; }; done
  rm -f "$d"/*.log
  cp "$d"/* "$out/"
  rm -rf "$d"
  echo "wrote $(for f in $files; do printf '%s ' "$out/$f"; done)"
}
hil forearm-force "forearm-force-hil.json forearm-force-hil-skin.json forearm-force-hil-no_skin.json" skin no_skin
hil forearm-force "forearm-force-hil-parallel-skin.json" parallel
hil wall-push "wall-push-hil.json wall-push-hil-force.svg wall-push-hil-com.svg" nominal
hil switch-support-mujoco "switch-support-hil.json" nominal
hil icub-wall-push-mujoco "icub-wall-push-mujoco-hil.json icub-wall-push-mujoco-hil-force.svg icub-wall-push-mujoco-hil-com.svg" nominal
hil icub-balance-mujoco "icub-balance-mujoco-hil.json icub-balance-mujoco-hil-com.svg" side_swing_2cm
hil icub-forearm-force "icub-forearm-force-hil.json icub-forearm-force-hil-skin.json icub-forearm-force-hil-no_skin.json" skin no_skin
hil calibrate-skin "calibrate-skin-hil.json calibrate-skin-hil-table.json" hil_rate
