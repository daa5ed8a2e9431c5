#!/usr/bin/env bash
# HIL: an F/T board killed mid-run puts the controller in safe mode (gravity compensation and
# damping), and it resumes normal control by itself when the board comes back.
source "$(dirname "$0")/lib.sh"
: "${SKINWBC_BENCH_LOGS:?}" "${SKINWBC_BIN:?}"
L=$SKINWBC_BENCH_LOGS
seen() { test "$(grep -c "$1" "$L/controller.log")" -ge "$2"; }  # seen TEXT N: N lines of the controller say TEXT
check "the controller reached normal control" wait_for 40 seen 'state normal' 1
wait_for 10 lines_at_least 2 'controller: t=' "$L/controller.log"  # two status lines of normal control
kill -9 "$(cat "$L/ft.pid")"
check "the F/T board's death puts it in safe mode (stale mask 0x1)" wait_for 40 seen 'state SAFE (stale mask 0x1)' 1
"$SKINWBC_BIN/boards/posix/skinwbc-ft-board" --address 5 --serial 200 --lock-step > "$L/ft2.log" 2>&1 &
ft2=$!
check "it resumes normal control when the board is back" wait_for 40 seen 'state normal' 2
grep -E "controller: state" "$L/controller.log"
dev=$(grep -o 'max |q - q0| = [0-9.]*' "$L/motor.log" | tail -n 1 | awk '{print $NF}')
check "the robot held its posture throughout (max joint deviation $dev deg < 3)" lt "$dev" 3
kill $ft2
finish
