#!/usr/bin/env bash
# HIL: the controller on the whole bench robot (skin board 2, F/T board 5, 8 motor boards) with its
# DDS side. skinwbc-monitor must see every topic (and the skin press as a contact on the forearm);
# bad references are rejected with a reason, good ones accepted; the robot holds its posture.
source "$(dirname "$0")/lib.sh"
: "${SKINWBC_BENCH_LOGS:?}" "${SKINWBC_BIN:?}"
L=$SKINWBC_BENCH_LOGS
M=$SKINWBC_BIN/host/apps/monitor
check "the controller reached normal control" wait_for 30 grep -q 'state normal' "$L/controller.log"

# In lock step the stimuli run on board time (SYNCs), and UML's rate varies (35-100 Hz seen): record
# until the controller has run 1300 cycles, past the press (600 ms) and its F/T ramp (to 1000 ms).
span=(--seconds 8)
grep -q 'lock step' "$L/controller.log" && span=(--seconds 120 --until-cycles 1300)
rc=0
"$M/skinwbc-monitor" "${span[@]}" --interval 2 --plain --expect-all --csv "$L/csv" > "$L/monitor.log" 2>&1 || rc=$?
tail -n 22 "$L/monitor.log"
check "the monitor saw every topic (exit $rc)" eq "$rc" 0
for t in joint_state torque_command ft skin contacts controller_status; do
  rows=0
  [ -f "$L/csv/$t.csv" ] && rows=$(($(wc -l < "$L/csv/$t.csv") - 1))
  check "recorded $t to CSV ($rows rows)" lt 0 "$rows"
done
contacts=0
[ -f "$L/csv/contacts.csv" ] && contacts=$(grep -c ',r_forearm,' "$L/csv/contacts.csv") || contacts=0
check "the skin press is a contact on r_forearm ($contacts samples)" lt 0 "$contacts"
if grep -q 'lock step' "$L/controller.log"; then  # free-running, the press may come before the F/T tare is done
  fmax=$(awk -F, 'NR > 1 { f = sqrt($10 * $10 + $11 * $11 + $12 * $12); if (f > m) m = f } END { printf "%.2f", m }' "$L/csv/contacts.csv")
  check "its force is estimated from the F/T sensor (max |f| $fmax N)" lt 0.5 "$fmax"
fi
# UML runs every process of the bench on one CPU and each DDS tool's start stalls it (up to ~0.8 s
# seen): the stale checks may trip meanwhile, and free-running, the plant runs on without the
# controller. So here: the state changes are shown, the posture is asserted in lock step only (the
# plant waits for the controller), and control must be normal at the end.
grep -E 'controller: state' "$L/controller.log"
# The simulator prints its status once a second of wall time and of simulated time; wait for one.
wait_for 20 grep -q 'since the first command' "$L/motor.log"
dev=$(grep -o 'since the first command [0-9.]*' "$L/motor.log" | tail -n 1 | awk '{print $NF}')
if grep -q 'lock step' "$L/controller.log"; then
  # The controller's cycle waits for every motor board's complete answer to its own SYNC
  # (SensorHub::motors_complete); before it did, a 5-period timeout let cycles run on states one
  # or more SYNCs old, and the plant diverged (docs/runtime.md).
  check "the robot holds its posture in lock step (max deviation $dev deg < 3)" lt "$dev" 3
else
  echo "info the robot's max joint deviation since control began: ${dev:-?} deg"
fi

# ref ARGS...: skinwbc-reference's output in $out, its exit status in $rc. Each call starts a DDS
# participant in a guest whose one CPU the lock step keeps busy: 2-3 s a call here, 15-20 s seen
# when the host was loaded; the bench's --timeout (tests/hil/CMakeLists.txt) leaves room for that.
ref() {
  local t0=$EPOCHREALTIME
  rc=0; out=$("$M/skinwbc-reference" "$@" 2>&1) || rc=$?; echo "$out"
  awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "info skinwbc-reference took %.1f s\n", b - a }'
}
has() { grep -q "$1" <<< "$2"; }
ref r_hand --position nan 0 0
check "a non-finite reference is rejected (exit $rc)" eq "$rc" 2
check "as not finite" has 'not finite' "$out"
ref elbow --position 0 0 0
check "a reference to an unknown task is rejected (exit $rc)" eq "$rc" 2
check "as an unknown task" has "unknown task 'elbow'" "$out"
ref r_hand --position 0.3 0 50
check "an out-of-range reference is rejected (exit $rc)" eq "$rc" 2
check "as outside its range" has 'outside' "$out"
ref r_hand --kp 120 --kd 22
check "new gains are accepted (exit $rc)" eq "$rc" 0
ref l_hand --disable
check "disabling a task is accepted (exit $rc)" eq "$rc" 0
check "the controller logged the rejections" wait_for 5 lines_at_least 3 'rejected' "$L/controller.log"
last=$(grep -E 'controller: state (normal|SAFE)' "$L/controller.log" | tail -n 1)
check "control is normal at the end ($last)" has 'state normal' "$last"
finish
