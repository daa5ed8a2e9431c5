#!/usr/bin/env bash
# HIL scenario wall-push (chapter 6, Test 3): MuJoCo's floating robot (skinwbc-motor-sim --plant
# mujoco --scene wall-push) as the motor boards on CAN, skinwbc-controller running FloatingTsid
# with control.script in lock step (tests/hil/controller-wall-push.yaml). Scored from the
# simulator's truth as direct mode scores itself (skinwbc-scenario score-wall-push), then compared
# with direct mode over the same time.
# Run as `skinwbc-scenario wall-push --mode hil --run nominal|lossy|sim-master`
# (host/sim/scenarios/wall-push.yaml: the bench's processes and the tolerances asserted here).
# Usage (inside the bench): scenario-wall-push.sh SECONDS [lossy|sim-master]. lossy: the motor
# boards lose 5 % of the frames they receive (skinwbc-motor-sim --drop 0.05: torque commands and
# SYNCs); the robot must stay up and the force error within 2x of the nominal run's. sim-master:
# the simulator is the clock (--sync-master, the controller --mode follow); as nominal.
# Writes $SKINWBC_RESULTS/wall-push-hil[-lossy].json if set.
set -uo pipefail
: "${SKINWBC_BENCH_LOGS:?}" "${SKINWBC_BIN:?}"
seconds=${1:-9} fault=${2:-}
source "$(dirname "$0")/scenario-common.sh"
S=$SKINWBC_BIN/host/sim/skinwbc-scenario
SCN=${SKINWBC_SCENARIO:-wall-push}  # the scenario file
get() { "$S" "$SCN" --get "$1" || { echo "scenario-wall-push.sh: $SCN has no $1" >&2; exit 2; }; }
# Tolerances against direct mode (the true base there, leg odometry and the boards' quantisation
# here: docs/results.md), and the nominal run's figures for the lossy one.
TOL_F=$(get hil.tolerance.force_rmse_N) TOL_C=$(get hil.tolerance.com_rmse_mm)
NOMINAL_F=$(get hil.tolerance.nominal_force_rmse_N) NOMINAL_C=$(get hil.tolerance.nominal_com_rmse_mm)
started script "$seconds"
simulate_until "$end"
grep -E 'controller: (state|script)' "$L/controller.log"
grep 'sync-timeouts' "$L/controller.log" | tail -n 1
tail -n 1 "$L/motor.log"
check "control stayed normal" "! grep -q 'state SAFE' '$L/controller.log'"
awk -F, -v e="$end" 'NR == 1 || $1 <= e' "$L/truth.csv" > "$L/truth-scored.csv"
zmax=$(awk -F, 'NR == 2 { z0 = $6 } NR > 1 { d = $6 - z0; if (d < 0) d = -d; if (d > m) m = d } END { printf "%.4f", m }' "$L/truth-scored.csv")
check "the robot stood (its base moved ${zmax} m at most in height, < 0.05)" "awk -v z='$zmax' 'BEGIN { exit !(z < 0.05) }'"
mkdir -p "$L/results"
"$S" score-wall-push --truth "$L/truth-scored.csv@$cycle" --out "$L/results" | tee "$L/hil.txt"
mkdir -p "$L/direct"
"$S" "$SCN" --only equality --duration "$seconds" --out "$L/direct" | tee "$L/direct.txt"
read -r hf hc ff <<< "$(awk '{ for (i = 1; i <= NF; ++i) { if ($i == "force" && $(i+1) == "RMSE") f = $(i+2); if ($i == "COM" && $(i+1) == "RMSE") c = $(i+2); if ($i == "final") g = $(i+2) } } END { print f, c, g }' "$L/hil.txt")"
dj=$L/direct/$(get results).json
df=$(metric "$dj" equality force_rmse_N) dc=$(metric "$dj" equality com_rmse_mm)
hf=${hf%,} hc=${hc%,} ff=${ff%,}
echo "wall-push${fault:+ ($fault)} over ${seconds} s: hil force RMSE ${hf} N, COM RMSE ${hc} mm, final force ${ff} N; direct ${df} N, ${dc} mm"
check "the hand pushes the wall ($ff N along y at the end, -20 N asked)" "awk -v f='$ff' 'BEGIN { exit !(f < -18 && f > -22) }'"
if [ "$fault" = sim-master ]; then
  check "the simulator was the SYNC master" "grep -q 'the SYNC master' '$L/motor.log' && grep -q 'following the SYNC master' '$L/controller.log'"
fi
if [ "$fault" = lossy ]; then
  # Nominal over vcan: 2x its force error (docs/results.md) and the COM within 2x too.
  check "with 5 % of the frames lost, the force error stays within 2x of nominal ($hf <= 2 x $NOMINAL_F N)" "awk -v a='$hf' -v n='$NOMINAL_F' 'BEGIN { exit !(a <= 2 * n) }'"
  check "and the COM error within 2x of nominal ($hc <= 2 x $NOMINAL_C mm)" "awk -v a='$hc' -v n='$NOMINAL_C' 'BEGIN { exit !(a <= 2 * n) }'"
  check "frames were lost ($(grep -o '[0-9]* frames dropped' "$L/motor.log" | tail -n 1))" "grep -q '[1-9][0-9]* frames dropped' '$L/motor.log'"
else
  check "hil agrees with direct mode: force RMSE within $TOL_F N ($hf against $df)" "awk -v a='$hf' -v b='$df' -v t='$TOL_F' 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'"
  check "hil agrees with direct mode: COM RMSE within $TOL_C mm ($hc against $dc)" "awk -v a='$hc' -v b='$dc' -v t='$TOL_C' 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'"
fi
if [ -n "${SKINWBC_RESULTS:-}" ]; then
  mkdir -p "$SKINWBC_RESULTS" && cp "$L/results/wall-push-hil.json" "$SKINWBC_RESULTS/wall-push-hil${fault:+-$fault}.json" &&
    cp "$L/truth-scored.csv" "$SKINWBC_RESULTS/wall-push-hil${fault:+-$fault}-truth.csv" &&
    for k in force com; do cp "$L/results/wall-push-hil-$k.svg" "$SKINWBC_RESULTS/wall-push-hil${fault:+-$fault}-$k.svg"; done && echo "wrote $SKINWBC_RESULTS/wall-push-hil${fault:+-$fault}.json"
fi
exit $fail
