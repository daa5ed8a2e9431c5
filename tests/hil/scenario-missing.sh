#!/usr/bin/env bash
# HIL: a killed board is reported missing within 1 s.
set -uo pipefail
: "${SKINWBC_BIN:?}" "${SKINWBC_BENCH_LOGS:?}"
boards=$SKINWBC_BIN/host/apps/boards/skinwbc-boards
$boards watch --expect 2,5 --seconds 3 > "$SKINWBC_BENCH_LOGS/watch.out" &
watch=$!
sleep 1
t_kill=$(date +%s.%N)
kill -9 "$(cat "$SKINWBC_BENCH_LOGS/ft.pid")"
wait $watch
cat "$SKINWBC_BENCH_LOGS/watch.out"
line=$(grep 'board 5 MISSING' "$SKINWBC_BENCH_LOGS/watch.out" | head -n 1)
[ -n "$line" ] || { echo "FAIL: board 5 never reported missing"; exit 1; }
grep -q 'board 2 MISSING' "$SKINWBC_BENCH_LOGS/watch.out" && { echo "FAIL: board 2 reported missing"; exit 1; }
t_seen=$(awk '{print $NF}' <<<"$line")  # wall-clock time of the report
delay=$(awk -v s="$t_seen" -v k="$t_kill" 'BEGIN { printf "%.3f", s - k }')
echo "reported missing $delay s after the kill"
awk -v d="$delay" 'BEGIN { exit !(d > 0 && d < 1.0) }' || { echo "FAIL: not within 1 s"; exit 1; }
echo "1 passed, 0 failed"
