#!/usr/bin/env bash
# HIL scenario balance (chapter 6, Test 1, §6.4.2): MuJoCo's floating robot standing on the ground
# (skinwbc-motor-sim --plant mujoco --scene stand) as the motor boards on CAN, skinwbc-controller
# running FloatingTsid with its QP and the script that swings the COM 4 cm to either side and back
# (host/sim/scenarios/controllers/controller-icub-balance.yaml). Scored from the simulator's truth as
# direct mode scores itself (skinwbc-scenario score-balance); its hil metrics checked against their
# baselines (the scenario file's hil.metrics); direct mode over the same time printed beside them.
# Run as `skinwbc-scenario icub-balance-mujoco --mode hil`.
# Usage (inside the bench): scenario-balance.sh SECONDS [AXIS [SWING_M]]: the script's swing's axis
# (y) and amplitude (0: the thesis's), as the file's direct run of the same name (SKINWBC_HIL_RUN) has
# them. Writes $SKINWBC_RESULTS/NAME-hil.json
# (NAME the file's) if set and every check passed.
set -euo pipefail
source "$(dirname "$0")/scenario-common.sh"
: "${SKINWBC_BIN:?}"
seconds=${1:-8} axis=${2:-y} swing=${3:-0} run=${SKINWBC_HIL_RUN:-side_swing}
case $axis in x | y) ;; *) echo "FAIL scenario-balance.sh: the axis is x or y, not '$axis'"; exit 1 ;; esac
S=$SKINWBC_BIN/host/sim/skinwbc-scenario
SCN=${SKINWBC_SCENARIO:-icub-balance-mujoco}  # the scenario file
script_to_stop "$seconds"
grep -E 'controller: (state|script|stopped)' "$L/controller.log"
tail -n 1 "$L/motor.log"
check "control stayed normal" not grep -q 'state SAFE' "$L/controller.log"
awk -F, -v e="$end" 'NR == 1 || $1 <= e' "$L/truth.csv" > "$L/truth-scored.csv"
mkdir -p "$L/results" "$L/direct"
"$S" score-balance --axis "$axis" --swing-m "$swing" --truth "$L/truth-scored.csv@$cycle" --out "$L/results" > "$L/hil.txt"
cat "$L/hil.txt"
hj=$L/results/balance-hil.json
fallbacks=$(qp_fallbacks)
{ printf '{"%s": {' "$run"; tr -d '\n' < "$hj" | sed 's/^{//; s/}[[:space:]]*$//'
  printf ', "base_drop_mm": %s, "qp_fallbacks": %s}}\n' "$(base_drop_mm "$L/truth-scored.csv")" "$fallbacks"; } > "$L/hil-metrics.json"
score_file "$L/hil-metrics.json"
hc=$(json_num "$L/hil-metrics.json" com_rmse_mm)
dc=-  # direct mode over the same time, beside (not asserted; not rerun when rescoring)
if ! rescoring; then
  "$S" "$SCN" --only "$run" --duration "$seconds" --out "$L/direct" > "$L/direct.txt"
  dc=$(metric "$L/direct/$("$S" "$SCN" --get results).json" "$run" com_rmse_mm)
fi
echo "balance ($run) over ${seconds} s: hil COM RMSE ${hc} mm (direct ${dc} mm, the true base there; thesis $("$S" "$SCN" --get "thesis.$run.com_rmse_mm") mm)"
check_hil "$run" "$L/hil-metrics.json"
if [ -n "${SKINWBC_RESULTS:-}" ] && [ "$fail" -eq 0 ] && ! rescoring; then
  tag=$("$S" "$SCN" --get name)-hil  # icub-balance-mujoco-hil
  mkdir -p "$SKINWBC_RESULTS"
  provenance "$hj" "$SKINWBC_RESULTS/$tag.json"
  cp "$L/truth-scored.csv" "$SKINWBC_RESULTS/$tag-truth.csv"
  cp "$L/results/balance-hil-com.svg" "$SKINWBC_RESULTS/$tag-com.svg"
  echo "wrote $SKINWBC_RESULTS/$tag.json"
fi
finish
