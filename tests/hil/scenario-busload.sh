#!/usr/bin/env bash
# HIL: bus-load accounting against a hand-computed frame count. An F/T board in lock step answers
# N SYNCs with exactly N force and N torque frames; can-utils candump records the bus and
# skinwbc-candump counts the recording.
set -uo pipefail
: "${SKINWBC_BIN:?}" "${SKINWBC_BENCH_LOGS:?}"
n=500
log=$SKINWBC_BENCH_LOGS/bus.log
# Recording once candump's socket is bound (its receiver appears in the kernel's list), not after
# a guessed sleep: CI once lost the first 24 cycles that way. A 16 MiB socket buffer: in UML,
# candump may not run until the 1500 frames have come (a 1 MiB one held 992 of them).
receivers() { grep -c vcan0 /proc/net/can/rcvlist_all 2>/dev/null || echo 0; }
before=$(receivers)
candump -L -r 16777216 vcan0 > "$log" &
dump=$!
for _ in $(seq 100); do [ "$(receivers)" -gt "$before" ] && break; sleep 0.05; done
[ "$(receivers)" -gt "$before" ] || { echo "FAIL: candump's receiver never appeared (/proc/net/can/rcvlist_all)"; cat /proc/net/can/rcvlist_all; exit 1; }
"$SKINWBC_BIN/tests/hil/skinwbc-sync-master" --cycles $n --wait-ft 5 || exit 1
sleep 0.3
kill $dump; wait $dump 2>/dev/null
stats=$("$SKINWBC_BIN/host/apps/candump/skinwbc-candump" --log "$log" --quiet --stats)
echo "$stats"
count() { awk -v c="$1" '$1 == c {print $2}' <<<"$stats"; }
fails=0
[ "$(count sync)" = "$n" ] || { echo "FAIL: sync frames $(count sync), want $n"; fails=$((fails + 1)); }
[ "$(count ft)" = "$((2 * n))" ] || { echo "FAIL: F/T frames $(count ft), want $((2 * n))"; fails=$((fails + 1)); }
lines=$(wc -l < "$log")
[ "$(count total)" = "$lines" ] || { echo "FAIL: total $(count total), candump recorded $lines"; fails=$((fails + 1)); }
grep -q undecodable <<<"$stats" && { echo "FAIL: undecodable frames"; fails=$((fails + 1)); }
echo "$((4 - fails)) passed, $fails failed"
[ $fails -eq 0 ]
