#!/usr/bin/env bash
# make results: scenario forearm-force (§4.3.2) in direct mode, MuJoCo as the robot:
# build/results/forearm-force.{json,csv}.
set -euo pipefail
build=${1:?usage: forearm-force.sh BUILD_DIR OUT_DIR}
out=${2:?usage: forearm-force.sh BUILD_DIR OUT_DIR}
mkdir -p "$out"
"$build/host/sim/skinwbc-scenario" forearm-force --out "$out"
