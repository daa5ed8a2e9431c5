#!/usr/bin/env bash
# HIL: bus-load accounting against a hand-computed frame count. An F/T board in lock step answers
# N SYNCs with exactly N force and N torque frames; can-utils candump records the bus and
# skinwbc-candump counts the recording (the marker Pings count as mgmt).
set -uo pipefail
: "${SKINWBC_BIN:?}" "${SKINWBC_BENCH_LOGS:?}"
n=500
log=$SKINWBC_BENCH_LOGS/bus.log
# Line-buffered, so that the log is whole when candump is stopped; recording once a marker (a
# Ping to address 14, where no board is: mgmt, decodable) is in the log, not after a guessed sleep.
stdbuf -oL candump -L vcan0 > "$log" &
dump=$!
for _ in $(seq 100); do
  cansend vcan0 20E#01
  sleep 0.1
  grep -q '20E#01' "$log" && break
done
grep -q '20E#01' "$log" || { echo "FAIL: candump recorded nothing in 10 s"; exit 1; }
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
