#!/usr/bin/env bash
# make results: the thesis's chapter 6 tests on the floating-base humanoid (§6.4):
# build/results/{balance,squat,wall-push,switch-support}.{json,csv}.
set -euo pipefail
build=${1:?usage: floating.sh BUILD_DIR OUT_DIR}
out=${2:?usage: floating.sh BUILD_DIR OUT_DIR}
mkdir -p "$out"
"$build/host/control/skinwbc-floating-tests" --out "$out"
