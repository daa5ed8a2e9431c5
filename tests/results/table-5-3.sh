#!/usr/bin/env bash
# make results: Table 5.3 (TSID, UF, WBCF on F, T2, T1, P; 10 s each) and the Fig. 5.4 sweep:
# build/results/table-5-3.{json,csv}, build/results/fig-5-4.csv.
source "$(dirname "$0")/lib-results.sh"
build=${1:?usage: table-5-3.sh BUILD_DIR OUT_DIR}
out=${2:?usage: table-5-3.sh BUILD_DIR OUT_DIR}
script_command="skinwbc-table-5-3 --duration 10"
d=$(fresh)
"$build/host/control/skinwbc-table-5-3" --duration 10 --json "$d/table-5-3.json" --csv "$d/table-5-3.csv" --fig54 "$d/fig-5-4.csv"
stamp "$d/table-5-3.json"
mkdir -p "$out"
cp "$d"/* "$out/"
rm -rf "$d"
echo "wrote $out/table-5-3.json (.csv) and $out/fig-5-4.csv"
