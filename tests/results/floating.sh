#!/usr/bin/env bash
# make results: the thesis's chapter 6 tests on the floating-base humanoid (§6.4):
# build/results/{balance,squat,wall-push,switch-support}.{json,csv}.
source "$(dirname "$0")/lib-results.sh"
build=${1:?usage: floating.sh BUILD_DIR OUT_DIR}
out=${2:?usage: floating.sh BUILD_DIR OUT_DIR}
script_command="skinwbc-floating-tests --out DIR"
d=$(fresh)
"$build/host/control/skinwbc-floating-tests" --out "$d"
for n in balance squat wall-push switch-support; do stamp "$d/$n.json"; done
mkdir -p "$out"
cp "$d"/* "$out/"
rm -rf "$d"
echo "wrote $out/{balance,squat,wall-push,switch-support}.json"
