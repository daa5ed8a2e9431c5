#!/usr/bin/env bash
# HIL: an F/T board killed mid-run puts the controller in safe mode (gravity compensation and
# damping), and it resumes normal control by itself when the board comes back.
set -uo pipefail
: "${SKINWBC_BENCH_LOGS:?}" "${SKINWBC_BIN:?}"
L=$SKINWBC_BENCH_LOGS
fail=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }
wait_for() { for _ in $(seq 80); do [ "$(grep -c "$1" "$L/controller.log")" -ge "$2" ] && return 0; sleep 0.5; done; return 1; }
check "the controller reached normal control" "wait_for 'state normal' 1"
sleep 2
kill -9 "$(cat "$L/ft.pid")"
check "the F/T board's death puts it in safe mode (stale mask 0x1)" "wait_for 'state SAFE (stale mask 0x1)' 1"
"$SKINWBC_BIN/boards/posix/skinwbc-ft-board" --address 5 --serial 200 --lock-step > "$L/ft2.log" 2>&1 &
check "it resumes normal control when the board is back" "wait_for 'state normal' 2"
grep -E "controller: state" "$L/controller.log"
dev=$(grep -o 'max |q - q0| = [0-9.]*' "$L/motor.log" | tail -n 1 | awk '{print $NF}')
check "the robot held its posture throughout (max joint deviation ${dev:-?} deg < 3)" "awk -v d='${dev:-99}' 'BEGIN { exit !(d < 3) }'"
kill %1 2>/dev/null
[ $fail -eq 0 ] && echo "passed" || echo "failed"
exit $fail
