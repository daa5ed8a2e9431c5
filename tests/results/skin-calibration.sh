#!/usr/bin/env bash
# make results: the skin spatial calibration of the generated forearm (ch. 2) with the default
# (iCub-like) noise: build/results/skin-calibration.{json,csv,svg} and the estimated taxel file.
source "$(dirname "$0")/lib-results.sh"
bin=${1:?usage: skin-calibration.sh BUILD_DIR OUT_DIR}/host/estimation/apps
out=${2:?usage: skin-calibration.sh BUILD_DIR OUT_DIR}
script_command="skinwbc-skin-dataset, then skinwbc-calibrate --json"
d=$(fresh)
"$bin/skinwbc-skin-dataset" -o "$d/forearm-pokes.txt" --reference "$d/forearm-taxels-true.txt" --mesh "$d/forearm-mesh.txt"
# The design as §2.4's layout: the generated patch's own positions.
"$bin/skinwbc-calibrate" "$d/forearm-pokes.txt" --reference "$d/forearm-taxels-true.txt" --mesh "$d/forearm-mesh.txt" \
  --layout "$d/forearm-taxels-true.txt" -o "$d/forearm-taxels.txt" --json "$d/skin-calibration.json" --csv "$d/skin-calibration.csv" --svg "$d/skin-calibration.svg"
stamp "$d/skin-calibration.json"
mkdir -p "$out"
cp "$d"/* "$out/"
rm -rf "$d"
echo "wrote $out/skin-calibration.json (.csv, .svg)"
