#!/usr/bin/env bash
# make results: the scenarios in direct mode, MuJoCo as the robot:
# build/results/forearm-force.{json,csv} (§4.3.2) and build/results/wall-push-mujoco.json (§6.4.4).
set -euo pipefail
build=${1:?usage: scenarios.sh BUILD_DIR OUT_DIR}
out=${2:?usage: scenarios.sh BUILD_DIR OUT_DIR}
mkdir -p "$out"
"$build/host/sim/skinwbc-scenario" forearm-force --out "$out"
"$build/host/sim/skinwbc-scenario" wall-push --out "$out"
