#!/usr/bin/env bash
# HIL scenario switch-support (chapter 6, Test 4, §6.4.5): MuJoCo's floating robot standing on the
# ground (skinwbc-motor-sim --plant mujoco --scene stand) as the motor boards on CAN,
# skinwbc-controller running FloatingTsid with its QP and the script that moves the COM over the
# left sole, releases the right sole and engages it again (tests/hil/controller-switch-support.yaml).
# Scored from the simulator's truth (skinwbc-scenario score-switch-support), then compared with
# direct mode (the same test on MuJoCo with the true base).
# Run as `skinwbc-scenario switch-support-mujoco --mode hil` (host/sim/scenarios/switch-support-mujoco.yaml:
# the bench's processes and the bounds and tolerances asserted here).
# Usage (inside the bench): scenario-switch-support.sh SECONDS. Writes $SKINWBC_RESULTS/switch-support-hil.json if set.
set -uo pipefail
: "${SKINWBC_BENCH_LOGS:?}" "${SKINWBC_BIN:?}"
seconds=${1:-12}
source "$(dirname "$0")/scenario-common.sh"
S=$SKINWBC_BIN/host/sim/skinwbc-scenario
SCN=${SKINWBC_SCENARIO:-switch-support-mujoco}  # the scenario file
get() { "$S" "$SCN" --get "$1" || { echo "scenario-switch-support.sh: $SCN has no $1" >&2; exit 2; }; }
TOL_C=$(get hil.tolerance.com_rmse_mm) MAX_C=$(get max.switch.com_rmse_mm) MAX_REL=$(get hil.tolerance.released_N)
started script "$seconds"
simulate_until "$end"
grep -E 'controller: (state|script)' "$L/controller.log"
tail -n 1 "$L/motor.log"
check "control stayed normal" "! grep -q 'state SAFE' '$L/controller.log'"
awk -F, -v e="$end" 'NR == 1 || $1 <= e' "$L/truth.csv" > "$L/truth-scored.csv"
zmax=$(awk -F, 'NR == 2 { z0 = $6 } NR > 1 { d = $6 - z0; if (d < 0) d = -d; if (d > m) m = d } END { printf "%.4f", m }' "$L/truth-scored.csv")
check "the robot stood (its base moved ${zmax} m at most in height, < 0.05)" "awk -v z='$zmax' 'BEGIN { exit !(z < 0.05) }'"
mkdir -p "$L/results" "$L/direct"
"$S" score-switch-support --truth "$L/truth-scored.csv@$cycle" --out "$L/results" | tee "$L/hil.txt"
"$S" "$SCN" --duration "$seconds" --out "$L/direct" | tee "$L/direct.txt"
hj=$L/results/switch-support-hil.json dj=$L/direct/$(get results).json
hc=$(json_num "$hj" com_rmse_mm) f0=$(json_num "$hj" force_at_release_N) fr=$(json_num "$hj" force_released_N) fe=$(json_num "$hj" force_engaged_N)
dc=$(metric "$dj" switch com_rmse_mm)
echo "switch-support over ${seconds} s: hil COM RMSE ${hc} mm, the right sole ${f0} N at the release, ${fr} N released, ${fe} N engaged; direct COM ${dc} mm"
check "the right sole carried a support's share before its release ($f0 N > 50)" "awk -v f='$f0' 'BEGIN { exit !(f > 50) }'"
check "released, it carries almost nothing ($fr N < $MAX_REL)" "awk -v f='$fr' -v m='$MAX_REL' 'BEGIN { exit !(f < m) }'"
check "engaged again, it carries its share ($fe N > half of $f0)" "awk -v f='$fe' -v g='$f0' 'BEGIN { exit !(f > 0.5 * g) }'"
check "hil COM RMSE within the file's bound ($hc <= $MAX_C mm, 2x the thesis's)" "awk -v a='$hc' -v m='$MAX_C' 'BEGIN { exit !(a <= m) }'"
check "hil agrees with direct mode: COM RMSE within $TOL_C mm ($hc against $dc)" "awk -v a='$hc' -v b='$dc' -v t='$TOL_C' 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'"
if [ -n "${SKINWBC_RESULTS:-}" ]; then
  mkdir -p "$SKINWBC_RESULTS" && cp "$hj" "$SKINWBC_RESULTS/switch-support-hil.json" && cp "$L/truth-scored.csv" "$SKINWBC_RESULTS/switch-support-hil-truth.csv" &&
    cp "$L"/results/switch-support-hil-*.svg "$SKINWBC_RESULTS/" &&
    echo "wrote $SKINWBC_RESULTS/switch-support-hil.json"
fi
exit $fail
