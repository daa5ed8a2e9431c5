#!/usr/bin/env bash
# HIL: the controller (lock step, the SYNC master) holds the simulated humanoid with TSID; killing
# it makes every motor board zero its torque within the watchdog time.
set -uo pipefail
: "${SKINWBC_BENCH_LOGS:?}"
L=$SKINWBC_BENCH_LOGS
fail=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }
for _ in $(seq 60); do grep -q 'state normal' "$L/controller.log" && break; sleep 0.5; done
check "the controller reached normal control" "grep -q 'state normal' '$L/controller.log'"
sleep 4
grep -E "controller: (state|t=)" "$L/controller.log" | tail -n 3
tail -n 2 "$L/motor.log"
after=$(awk '/state normal/ {on = 1} on' "$L/controller.log")
check "it stayed there" "! grep -q 'state SAFE' <<<\"\$after\""
dev=$(grep -o 'max |q - q0| = [0-9.]*' "$L/motor.log" | tail -n 1 | awk '{print $NF}')
check "the robot holds its posture (max joint deviation ${dev:-?} deg < 3)" "awk -v d='${dev:-99}' 'BEGIN { exit !(d < 3) }'"
# State, not counts: a VM pause can trip a watchdog (and resume it) while the controller runs.
last_events() {
  for b in 6 7 8 9 10 11 12 13; do grep -E "board $b (watchdog|commands)" "$L/motor.log" | tail -n 1; done
}
for _ in $(seq 20); do [ "$(last_events | grep -c resumed)" -eq 8 ] && break; sleep 0.1; done
check "all 8 boards are driven by the controller" "[ \"\$(last_events | grep -c resumed)\" -eq 8 ]"
kill -9 "$(cat "$L/controller.pid")"
sleep 1
zeroed=$(last_events | grep -c zeroed)
check "killing the controller zeroes the torque on all 8 boards ($zeroed)" "[ '$zeroed' -eq 8 ]"
[ $fail -eq 0 ] && echo "passed" || echo "failed"
exit $fail
