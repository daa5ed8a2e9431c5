#!/usr/bin/env bash
# HIL: the controller (lock step, following the simulator's SYNCs) holds the simulated humanoid with
# TSID; killing it makes every motor board zero its torque within safety.motor_watchdog_ms plus one
# lock-step period, measured from the bus: candump's timestamps of each board's last torque command
# and of its first joint frame flagged as faulted (torque zeroed).
# Usage (inside the bench, skinwbc-motor-sim --sync-master with the config's watchdog, the
# controller --mode follow): scenario-controller.sh CONFIG.
source "$(dirname "$0")/lib.sh"
: "${SKINWBC_BENCH_LOGS:?}"
L=$SKINWBC_BENCH_LOGS
config=${1:?the config of the controller}
wd=$(sed -n 's/^ *motor_watchdog_ms: *\([0-9.]*\).*/\1/p' "$config")
need_num "$config: safety.motor_watchdog_ms" "$wd"
check "the simulated boards run the config's watchdog ($wd ms)" grep -q "watchdog $wd ms" "$L/motor.log"
check "the controller reached normal control" wait_for 30 grep -q 'state normal' "$L/controller.log"
# Normal control for 3 s of wall time (each motor-sim status line is a second).
wait_for 20 lines_at_least 4 'motor-sim: t=' "$L/motor.log"
grep -E "controller: (state|t=)" "$L/controller.log" | tail -n 3
tail -n 2 "$L/motor.log"
check "it stayed there" not grep -q 'state SAFE' "$L/controller.log"
dev=$(grep -o 'max |q - q0| = [0-9.]*' "$L/motor.log" | tail -n 1 | awk '{print $NF}')
check "the robot holds its posture (max joint deviation $dev deg < 3)" lt "$dev" 3
# State, not counts: a VM pause can trip a watchdog (and resume it) while the controller runs.
last_events() { for b in 6 7 8 9 10 11 12 13; do grep -E "board $b (watchdog|commands)" "$L/motor.log" | tail -n 1; done; }
boards_say() { [ "$(last_events | grep -c "$1")" -eq 8 ]; }  # boards_say WORD: the last event of all 8 boards
check "all 8 boards are driven by the controller" wait_for 5 boards_say resumed
# The bus, recorded around the kill (once candump's receiver is bound: /proc/net/can/rcvlist_all).
receivers() { awk '$1 == "vcan0" { n++ } END { print n + 0 }' /proc/net/can/rcvlist_all; }  # its entries, not its "(vcan0: no entry)"
before=$(receivers)
candump -L -r 16777216 vcan0 > "$L/bus.log" &
dump=$!
bound() { [ "$(receivers)" -gt "$before" ]; }
wait_for 5 bound
sleep 0.5
kill -9 "$(cat "$L/controller.pid")"
check "the boards' watchdogs tripped (8 zeroed)" wait_for 10 boards_say zeroed
sleep 0.5
kill "$dump"
wait "$dump" 2>/dev/null || echo "candump stopped"
# Per board: the last torque command (ID 0x00B: to board B), the first joint-position frame after
# it flagged faulted (ID 0x1B0, byte 7 bit 3), and the longest gap between SYNCs (ID 0x500) there.
declare -A last_cmd first_fault
sync_prev= gap=0
while read -r ts _ frame; do
  t=${ts//[()]/} id=${frame%%#*} data=${frame#*#}
  case $id in
    00[6-9A-D]) last_cmd[$((16#${id:2:1}))]=$t ;;
    500) [ -n "$sync_prev" ] && gap=$(awk -v a="$t" -v b="$sync_prev" -v g="$gap" 'BEGIN { d = a - b; print (d > g ? d : g) }'); sync_prev=$t ;;
    1[6-9A-D]0)
      b=$((16#${id:1:1}))
      if [ -n "${last_cmd[$b]:-}" ] && [ -z "${first_fault[$b]:-}" ] && (( (16#${data:14:2} & 8) != 0 )); then first_fault[$b]=$t; fi ;;
  esac
done < "$L/bus.log"
need_num "the longest SYNC gap" "$gap"
echo "the bus: $(wc -l < "$L/bus.log") frames recorded; longest gap between SYNCs $gap s"
for b in 6 7 8 9 10 11 12 13; do
  c=${last_cmd[$b]:-} z=${first_fault[$b]:-}
  need_num "board $b's last command" "$c"
  need_num "board $b's first faulted frame" "$z"
  d=$(awk -v a="$z" -v b="$c" 'BEGIN { printf "%.4f", a - b }')
  check "board $b zeroed its torque $d s after its last command (within $wd ms + one period, $gap s)" le "$d" "$(awk -v w="$wd" -v g="$gap" 'BEGIN { print w / 1000 + g }')"
  check "and not before its watchdog ($d s >= $wd ms)" ge "$d" "$(awk -v w="$wd" 'BEGIN { print w / 1000 }')"
done
finish
