#!/usr/bin/env bash
# HIL: the controller on the whole bench robot (skin board 2, F/T board 5, 8 motor boards) with its
# DDS side. skinwbc-monitor must see every topic (and the skin press as a contact on the forearm);
# bad references are rejected with a reason, good ones accepted; the robot holds its posture.
set -uo pipefail
: "${SKINWBC_BENCH_LOGS:?}" "${SKINWBC_BIN:?}"
L=$SKINWBC_BENCH_LOGS
M=$SKINWBC_BIN/host/apps/monitor
fail=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }
for _ in $(seq 60); do grep -q 'state normal' "$L/controller.log" && break; sleep 0.5; done
check "the controller reached normal control" "grep -q 'state normal' '$L/controller.log'"

# In lock step the stimuli run on board time (SYNCs), and UML's rate varies (35-100 Hz seen): record
# until the controller has run 1300 cycles, past the press (600 ms) and its F/T ramp (to 1000 ms).
span=(--seconds 8)
grep -q 'lock step' "$L/controller.log" && span=(--seconds 120 --until-cycles 1300)
"$M/skinwbc-monitor" "${span[@]}" --interval 2 --plain --expect-all --csv "$L/csv" > "$L/monitor.log" 2>&1
rc=$?
tail -n 22 "$L/monitor.log"
check "the monitor saw every topic" "[ $rc -eq 0 ]"
for t in joint_state torque_command ft skin contacts controller_status; do
  rows=$(($(wc -l < "$L/csv/$t.csv" 2>/dev/null || echo 1) - 1))
  check "recorded $t to CSV ($rows rows)" "[ $rows -gt 0 ]"
done
contacts=$(grep -c ',r_forearm,' "$L/csv/contacts.csv" 2>/dev/null)
check "the skin press is a contact on r_forearm (${contacts:-0} samples)" "[ '${contacts:-0}' -gt 0 ]"
if grep -q 'lock step' "$L/controller.log"; then  # free-running, the press may come before the F/T tare is done
  fmax=$(awk -F, 'NR > 1 { f = sqrt($10 * $10 + $11 * $11 + $12 * $12); if (f > m) m = f } END { printf "%.2f", m }' "$L/csv/contacts.csv")
  check "its force is estimated from the F/T sensor (max |f| $fmax N)" "awk -v f='$fmax' 'BEGIN { exit !(f > 0.5) }'"
fi
# UML runs every process of the bench on one CPU and each DDS tool's start stalls it (up to ~0.8 s
# seen): the stale checks may trip meanwhile, and free-running, the plant runs on without the
# controller. So here: the state changes are shown, the posture is asserted in lock step only (the
# plant waits for the controller), and control must be normal at the end.
grep -E 'controller: state' "$L/controller.log"
# The simulator prints its status once a second of wall time and of simulated time; wait for one.
for _ in $(seq 40); do grep -q 'since the first command' "$L/motor.log" && break; sleep 0.5; done
dev=$(grep -o 'since the first command [0-9.]*' "$L/motor.log" | tail -n 1 | awk '{print $NF}')
[ -n "$dev" ] || { echo "motor-sim's log has no status line; its tail:"; tail -n 5 "$L/motor.log"; }
if grep -q 'lock step' "$L/controller.log"; then
  # The controller's cycle waits for every motor board's complete answer to its own SYNC
  # (SensorHub::motors_complete); before it did, a 5-period timeout let cycles run on states one
  # or more SYNCs old, and the plant diverged (docs/runtime.md).
  check "the robot holds its posture in lock step (max deviation ${dev:-?} deg < 3)" "awk -v d='${dev:-999}' 'BEGIN { exit !(d < 3) }'"
else
  echo "info the robot's max joint deviation since control began: ${dev:-?} deg"
fi

out=$("$M/skinwbc-reference" r_hand --position nan 0 0 2>&1); rc=$?
echo "$out"
check "a non-finite reference is rejected (exit $rc)" "[ $rc -eq 2 ] && grep -q 'not finite' <<<\"\$out\""
out=$("$M/skinwbc-reference" elbow --position 0 0 0 2>&1); rc=$?
echo "$out"
check "a reference to an unknown task is rejected (exit $rc)" "[ $rc -eq 2 ] && grep -q \"unknown task 'elbow'\" <<<\"\$out\""
out=$("$M/skinwbc-reference" r_hand --position 0.3 0 50 2>&1); rc=$?
echo "$out"
check "an out-of-range reference is rejected (exit $rc)" "[ $rc -eq 2 ] && grep -q 'outside' <<<\"\$out\""
out=$("$M/skinwbc-reference" r_hand --kp 120 --kd 22 2>&1); rc=$?
echo "$out"
check "new gains are accepted (exit $rc)" "[ $rc -eq 0 ]"
out=$("$M/skinwbc-reference" l_hand --disable 2>&1); rc=$?
echo "$out"
check "disabling a task is accepted (exit $rc)" "[ $rc -eq 0 ]"
check "the controller logged the rejections" "[ \"\$(grep -c 'rejected' '$L/controller.log')\" -ge 3 ]"
sleep 1
last=$(grep -E 'controller: state (normal|SAFE)' "$L/controller.log" | tail -n 1)
check "control is normal at the end ($last)" "[[ \"\$last\" == *'state normal'* ]]"
[ $fail -eq 0 ] && echo "passed" || echo "failed"
exit $fail
