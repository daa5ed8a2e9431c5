#!/usr/bin/env bash
# make results: the skin spatial calibration of the generated forearm (ch. 2) with the default
# (iCub-like) noise: build/results/skin-calibration.{json,csv,svg} and the estimated taxel file.
set -euo pipefail
bin=${1:?usage: skin-calibration.sh BUILD_DIR OUT_DIR}/host/estimation/apps
out=${2:?usage: skin-calibration.sh BUILD_DIR OUT_DIR}
mkdir -p "$out"
"$bin/skinwbc-skin-dataset" -o "$out/forearm-pokes.txt" --reference "$out/forearm-taxels-true.txt" --mesh "$out/forearm-mesh.txt"
"$bin/skinwbc-calibrate" "$out/forearm-pokes.txt" --reference "$out/forearm-taxels-true.txt" --mesh "$out/forearm-mesh.txt" \
  -o "$out/forearm-taxels.txt" --json "$out/skin-calibration.json" --csv "$out/skin-calibration.csv" --svg "$out/skin-calibration.svg"
echo "wrote $out/skin-calibration.json (.csv, .svg)"
