#!/usr/bin/env bash
# HIL: MuJoCo as the robot (skinwbc-motor-sim --plant mujoco, scene forearm-press): a bar presses
# into the right forearm at 0.5 s. Its skin and F/T physics reach the posix boards through the
# sensor channel and go through their own firmware and CAN; the controller locates the contact
# with the skin (checked against MuJoCo's truth) and estimates its force from the F/T sensor.
# ctest hil_sim_forearm_press. By hand, from build/host/tests/hil (B=build/host, S=tests/hil):
#   $S/skinwbc-bench --timeout 220 \
#     --start "motor=$B/host/apps/motor_sim/skinwbc-motor-sim --addresses 6,7,8,9,10,11,12,13 --watchdog-ms 500 --arms-forward
#              --plant mujoco --motor-cutoff-hz 0 --scene forearm-press --sensors /skinwbc-sensors --skin-board 2 --ft-board 5
#              --truth \$SKINWBC_BENCH_LOGS/truth.csv" \
#     --start "ft=$B/boards/posix/skinwbc-ft-board --address 5 --serial 200 --sensors /skinwbc-sensors --lock-step" \
#     --start "skin=$B/boards/posix/skinwbc-skin-board --address 2 --serial 100 --triangles 0x007F --sensors /skinwbc-sensors --lock-step" \
#     --start "controller=$B/host/apps/controller/skinwbc-controller $S/controller-full.yaml" -- $S/scenario-sim-forearm-press.sh
source "$(dirname "$0")/lib.sh"
: "${SKINWBC_BIN:?}"
L=${SKINWBC_RESCORE:-${SKINWBC_BENCH_LOGS:?}}
M=$SKINWBC_BIN/host/apps/monitor
# Our baselines (this script's own, measured here: docs/results.md) and the bounds, within 3x them.
# Six runs (2026-12-17 and -20): the localisation 4.403 mm in each (the lock step fixes it), the
# force error 0.0011-0.0030 N. Change them on purpose only, and say why in the commit.
LOC_MM=4.40 LOC_MAX_MM=13         # the skin's contact against MuJoCo's
FORCE_N=0.0016 FORCE_MAX_N=0.0047 # the F/T estimate's |f| against the truth's (mean of six runs)
if ! rescoring; then
  check "the controller reached normal control" wait_for 30 grep -q 'state normal' "$L/controller.log"
  # Until the press is on (the truth's force above 0.5 N).
  pressed() { awk -F, 'NR > 1 && sqrt($5 * $5 + $6 * $6 + $7 * $7) > 0.5 { found = 1 } END { exit !found }' "$L/truth.csv" 2> /dev/null; }
  check "MuJoCo's bar presses the forearm" wait_for 30 pressed
  "$M/skinwbc-monitor" --seconds 8 --interval 4 --plain --csv "$L/csv" > "$L/monitor.log" 2>&1
  tail -n 12 "$L/monitor.log"
fi
# The truth while pressed: the mean contact point (r_forearm frame) and force norm.
# (no process substitution: the guest has no /dev/fd)
read -r tx ty tz tf <<< "$(awk -F, 'NR > 1 { f = sqrt($5 * $5 + $6 * $6 + $7 * $7); if (f > 0.5) { x += $8; y += $9; z += $10; s += f; n++ } }
  END { if (n) printf "%.4f %.4f %.4f %.3f\n", x / n, y / n, z / n, s / n; else print "nan nan nan nan" }' "$L/truth.csv")"
read -r ex ey ez ef n <<< "$(awk -F, 'NR > 1 && $3 == "r_forearm" { x += $4; y += $5; z += $6; s += sqrt($10 * $10 + $11 * $11 + $12 * $12); n++ }
  END { if (n) printf "%.4f %.4f %.4f %.4f %d\n", x / n, y / n, z / n, s / n, n; else print "nan nan nan nan 0" }' "$L/csv/contacts.csv")"
echo "truth:    contact at ($tx, $ty, $tz) m in r_forearm, |f| $tf N at the impact (rows above 0.5 N)"
echo "estimate: contact at ($ex, $ey, $ez) m in r_forearm, |f| $ef N ($n samples)"
d=$(awk -v a="$tx" -v b="$ty" -v c="$tz" -v x="$ex" -v y="$ey" -v z="$ez" 'BEGIN { printf "%.3f", 1000 * sqrt((a-x)^2 + (b-y)^2 + (c-z)^2) }')
# The force: the truth's mean |f| once the impact is over (0.2 s after the first row above 0.5 N,
# while the monitor samples), against the F/T estimate's mean. A tare biased by the start's
# transient read about 1.1 N more than the truth here (docs/results.md).
ts=$(awk -F, 'NR > 1 { f = sqrt($5 * $5 + $6 * $6 + $7 * $7); if (!t0 && f > 0.5) t0 = $1; if (t0 && $1 >= t0 + 0.2) { s += f; n++ } }
  END { if (n) printf "%.4f\n", s / n; else print "nan" }' "$L/truth.csv")
df=$(awk -v e="$ef" -v t="$ts" 'BEGIN { d = e - t; printf "%.4f", d < 0 ? -d : d }')
echo "force:    truth's mean |f| after the impact $ts N; the estimate's $ef N"
# The figures the checks read, as scored (the self-test of the checks breaks them here).
printf '{"press": {"localisation_mm": %s, "force_error_N": %s, "truth_force_N": %s, "contact_samples": %s}}\n' "$d" "$df" "$ts" "$n" > "$L/press.json"
score_file "$L/press.json"
d=$(json_num "$L/press.json" localisation_mm)
df=$(json_num "$L/press.json" force_error_N)
ts=$(json_num "$L/press.json" truth_force_N)
n=$(json_num "$L/press.json" contact_samples)
check "the controller sees the contact on r_forearm ($n samples)" lt 0 "$n"
check "the skin locates it within $LOC_MAX_MM mm of MuJoCo's contact ($d mm; baseline $LOC_MM)" le "$d" "$LOC_MAX_MM"
check "the truth's force is a press ($ts N > 0.1)" lt 0.1 "$ts"
check "the F/T sensor gives the contact its force (within $FORCE_MAX_N N: $df N; baseline $FORCE_N)" le "$df" "$FORCE_MAX_N"
finish
