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
set -uo pipefail
: "${SKINWBC_BENCH_LOGS:?}" "${SKINWBC_BIN:?}"
L=$SKINWBC_BENCH_LOGS
M=$SKINWBC_BIN/host/apps/monitor
fail=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }
for _ in $(seq 60); do grep -q 'state normal' "$L/controller.log" && break; sleep 0.5; done
check "the controller reached normal control" "grep -q 'state normal' '$L/controller.log'"
# Until the press is on (the truth's force above 0.5 N).
for i in $(seq 60); do
  awk -F, 'NR > 1 && sqrt($5 * $5 + $6 * $6 + $7 * $7) > 0.5 { found = 1 } END { exit !found }' "$L/truth.csv" 2>/dev/null && break
  [ $((i % 10)) -eq 0 ] && echo "waiting for the press: truth $(tail -n 1 "$L/truth.csv" 2>/dev/null | cut -c1-60); $(tail -n 1 "$L/motor.log")"
  sleep 0.5
done
check "MuJoCo's bar presses the forearm" "awk -F, 'NR > 1 && sqrt(\$5 * \$5 + \$6 * \$6 + \$7 * \$7) > 0.5 { f = 1 } END { exit !f }' '$L/truth.csv'"
"$M/skinwbc-monitor" --seconds 8 --interval 4 --plain --csv "$L/csv" > "$L/monitor.log" 2>&1
tail -n 12 "$L/monitor.log"
# The truth while pressed: the mean contact point (r_forearm frame) and force norm.
# (no process substitution: the guest has no /dev/fd)
read -r tx ty tz tf <<< "$(awk -F, 'NR > 1 { f = sqrt($5 * $5 + $6 * $6 + $7 * $7); if (f > 0.5) { x += $8; y += $9; z += $10; s += f; n++ } }
  END { if (n) printf "%.4f %.4f %.4f %.3f\n", x / n, y / n, z / n, s / n; else print "nan nan nan nan" }' "$L/truth.csv")"
read -r ex ey ez ef n <<< "$(awk -F, 'NR > 1 && $3 == "r_forearm" { x += $4; y += $5; z += $6; s += sqrt($10 * $10 + $11 * $11 + $12 * $12); n++ }
  END { if (n) printf "%.4f %.4f %.4f %.3f %d\n", x / n, y / n, z / n, s / n, n; else print "nan nan nan nan 0" }' "$L/csv/contacts.csv" 2>/dev/null)"
echo "truth rows pressed: $(awk -F, 'NR > 1 && sqrt($5 * $5 + $6 * $6 + $7 * $7) > 0.5' "$L/truth.csv" | wc -l) of $(wc -l < "$L/truth.csv"); last: $(tail -n 1 "$L/truth.csv")"
echo "truth:    contact at ($tx, $ty, $tz) m in r_forearm, |f| $tf N at the impact (rows above 0.5 N)"
echo "estimate: contact at ($ex, $ey, $ez) m in r_forearm, |f| $ef N ($n samples)"
check "the controller sees the contact on r_forearm" "[ '${n:-0}' -gt 0 ]"
d=$(awk -v a="$tx" -v b="$ty" -v c="$tz" -v x="$ex" -v y="$ey" -v z="$ez" 'BEGIN { printf "%.1f", 1000 * sqrt((a-x)^2 + (b-y)^2 + (c-z)^2) }')
check "the skin locates it within 8 mm of MuJoCo's contact (${d} mm)" "awk -v d='$d' 'BEGIN { exit !(d < 8) }'"
# The force: the truth's mean |f| once the impact is over (0.2 s after the first row above 0.5 N,
# while the monitor samples), against the F/T estimate's mean. A tare biased by the start's
# transient read about 1.1 N more than the truth here (docs/results.md).
ts=$(awk -F, 'NR > 1 { f = sqrt($5 * $5 + $6 * $6 + $7 * $7); if (!t0 && f > 0.5) t0 = $1; if (t0 && $1 >= t0 + 0.2) { s += f; n++ } }
  END { if (n) printf "%.3f\n", s / n; else print "nan" }' "$L/truth.csv")
echo "force:    truth's mean |f| after the impact $ts N; the estimate's $ef N"
check "the F/T sensor gives the contact its force (estimate $ef N, truth $ts N, within 0.15 N)" "awk -v e='$ef' -v t='$ts' 'BEGIN { d = e - t; if (d < 0) d = -d; exit !(t > 0.1 && d < 0.15) }'"
exit $fail
