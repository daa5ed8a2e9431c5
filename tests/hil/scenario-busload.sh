#!/usr/bin/env bash
# HIL: bus-load accounting against a hand-computed frame count. An F/T board in lock step answers
# N SYNCs with exactly N force and N torque frames; can-utils candump records the bus and
# skinwbc-candump counts the recording.
source "$(dirname "$0")/lib.sh"
: "${SKINWBC_BIN:?}" "${SKINWBC_BENCH_LOGS:?}"
n=500
log=$SKINWBC_BENCH_LOGS/bus.log
# Recording once candump's socket is bound (its receiver appears in the kernel's list), not after
# a guessed sleep. (CI once lost 24 cycles, put down to the sleep then; more likely lib.sh's
# wait_for, whose n leaked into recorded() below until ef56ecc.) A 16 MiB socket buffer: in UML,
# candump may not run until the 1500 frames have come (a 1 MiB one held 992 of them).
receivers() { awk '$1 == "vcan0" { n++ } END { print n + 0 }' /proc/net/can/rcvlist_all; }  # its entries, not its "(vcan0: no entry)"
before=$(receivers)
candump -L -r 16777216 vcan0 > "$log" &
dump=$!
bound() { [ "$(receivers)" -gt "$before" ]; }
wait_for 5 bound || { echo "FAIL (receivers before: $before) candump's receiver never appeared (/proc/net/can/rcvlist_all)"; cat /proc/net/can/rcvlist_all; exit 1; }
check "the SYNC master had every F/T answer" "$SKINWBC_BIN/tests/hil/skinwbc-sync-master" --cycles $n --wait-ft 5
# Until candump has written what it received (in UML it may run well after the frames came).
recorded() { [ "$(wc -l < "$log")" -ge $((3 * n)) ]; }
wait_for 10 recorded
kill $dump
wait $dump 2> /dev/null || echo "candump stopped"
stats=$("$SKINWBC_BIN/host/apps/candump/skinwbc-candump" --log "$log" --quiet --stats)
echo "$stats"
count() { awk -v c="$1" '$1 == c {print $2}' <<< "$stats"; }
sync=$(count sync) ft=$(count ft) total=$(count total)
check "sync frames $sync, want $n" eq "$sync" "$n"
check "F/T frames $ft, want $((2 * n))" eq "$ft" $((2 * n))
check "the load table's total $total is candump's $(wc -l < "$log") lines" eq "$total" "$(wc -l < "$log")"
check "no undecodable frames" not grep -q undecodable <<< "$stats"
finish
