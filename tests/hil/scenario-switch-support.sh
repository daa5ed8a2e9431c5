#!/usr/bin/env bash
# HIL scenario switch-support (chapter 6, Test 4, §6.4.5): MuJoCo's floating robot standing on the
# ground (skinwbc-motor-sim --plant mujoco --scene stand) as the motor boards on CAN,
# skinwbc-controller running FloatingTsid with its QP and the script that moves the COM over the
# left sole, releases the right sole and engages it again (host/sim/scenarios/controllers/controller-switch-support.yaml).
# Scored from the simulator's truth (skinwbc-scenario score-switch-support); its hil metrics checked
# against their baselines (host/sim/scenarios/switch-support-mujoco.yaml, hil.metrics); direct mode
# (the same test on MuJoCo with the true base) printed beside them.
# Run as `skinwbc-scenario switch-support-mujoco --mode hil`.
# Usage (inside the bench): scenario-switch-support.sh SECONDS. Writes $SKINWBC_RESULTS/switch-support-hil.json if set and every check passed.
source "$(dirname "$0")/scenario-common.sh"
: "${SKINWBC_BIN:?}"
seconds=${1:-12} run=${SKINWBC_HIL_RUN:-nominal}
S=$SKINWBC_BIN/host/sim/skinwbc-scenario
SCN=${SKINWBC_SCENARIO:-switch-support-mujoco}  # the scenario file
script_to_stop "$seconds"
grep -E 'controller: (state|script|stopped)' "$L/controller.log"
tail -n 1 "$L/motor.log"
score_floating switch-support
fallbacks=$(qp_fallbacks)
{ printf '{"%s": {' "$run"; tr -d '\n' < "$hj" | sed 's/^{//; s/}[[:space:]]*$//'
  printf ', "base_drop_mm": %s, "qp_fallbacks": %s}}\n' "$(base_drop_mm "$L/truth-scored.csv")" "$fallbacks"; } > "$L/hil-metrics.json"
score_file "$L/hil-metrics.json"
hc=$(json_num "$L/hil-metrics.json" com_rmse_mm)
f0=$(json_num "$L/hil-metrics.json" force_at_release_N)
fe=$(json_num "$L/hil-metrics.json" force_engaged_N)
dc=-  # direct mode over the same time, beside (not asserted; not rerun when rescoring)
if ! rescoring; then
  "$S" "$SCN" --duration "$seconds" --out "$L/direct" > "$L/direct.txt"
  dc=$(metric "$L/direct/$("$S" "$SCN" --get results).json" switch com_rmse_mm)
fi
echo "switch-support over ${seconds} s: hil COM RMSE ${hc} mm (direct ${dc} mm, the true base there), the right sole ${f0} N at the release, ${fe} N engaged"
check_hil "$run" "$L/hil-metrics.json"
check "engaged again, the right sole carries its share again ($fe N > half of $f0 N)" lt "$(awk -v f="$f0" 'BEGIN { print f / 2 }')" "$fe"
if [ -n "${SKINWBC_RESULTS:-}" ] && [ "$fail" -eq 0 ] && ! rescoring; then
  mkdir -p "$SKINWBC_RESULTS"
  provenance "$hj" "$SKINWBC_RESULTS/switch-support-hil.json"
  cp "$L/truth-scored.csv" "$SKINWBC_RESULTS/switch-support-hil-truth.csv"
  cp "$L"/results/switch-support-hil-*.svg "$SKINWBC_RESULTS/"
  echo "wrote $SKINWBC_RESULTS/switch-support-hil.json"
fi
finish
