#!/usr/bin/env bash
# HIL: a killed board is reported missing within 1 s, and the others are not.
source "$(dirname "$0")/lib.sh"
: "${SKINWBC_BIN:?}" "${SKINWBC_BENCH_LOGS:?}"
L=$SKINWBC_BENCH_LOGS
boards=$SKINWBC_BIN/host/apps/boards/skinwbc-boards
$boards watch --expect 2,5 --seconds 4 > "$L/watch.out" &
watch=$!
# Once the watch has seen both boards (its first report), not after a guessed sleep.
check "the watch sees both boards" wait_for 10 grep -q 'watching' "$L/watch.out"
# The kill's time from bash's own clock, just before the kill: a forked `date` or `cat` between the
# two can take tenths of a second in a loaded UML guest, and was counted as the watch's delay.
ft_pid=$(cat "$L/ft.pid")
need_num "the F/T board's pid" "$ft_pid"
t_kill=$EPOCHREALTIME
kill -9 "$ft_pid"
need_num "the kill's time" "$t_kill"
wait $watch || echo "the watch exited $? (3: a board went missing)"
cat "$L/watch.out"
line=$(grep 'board 5 MISSING' "$L/watch.out" | head -n 1) || line=
check "board 5 reported missing" test -n "$line"
check "board 2 never reported missing" not grep -q 'board 2 MISSING' "$L/watch.out"
t_seen=$(awk '{print $NF}' <<< "$line")  # wall-clock time of the report
need_num "the report's time" "$t_seen"
delay=$(awk -v s="$t_seen" -v k="$t_kill" 'BEGIN { printf "%.3f", s - k }')
# The watch's rule is 300 ms without a heartbeat; baseline 0.226-0.296 s over 5 runs (2026-12-20),
# the bound 3x its top, inside the 1 s that is asked for.
check "reported missing $delay s after the kill (within 0.9 s: 3x the baseline)" within "$delay" 0.45 0.45
finish
