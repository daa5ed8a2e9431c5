#!/usr/bin/env bash
# HIL: discovery, a parameter set/get round trip, errors, and NV persistence across a board restart.
source "$(dirname "$0")/lib.sh"
: "${SKINWBC_BIN:?}" "${SKINWBC_BENCH_LOGS:?}"
L=$SKINWBC_BENCH_LOGS
boards=$SKINWBC_BIN/host/apps/boards/skinwbc-boards
has() { grep -Eq "$1" <<< "$2"; }
# run CMD ARGS...: CMD's output in $out (stdout and stderr), its exit status in $rc.
run() { rc=0; out=$("$@" 2>&1) || rc=$?; echo "$out"; }
run $boards discover --expect 2,5
check "discover finds the skin board at 2" has '^2 +skin +1\.0\.0 +app +100' "$out"
check "discover finds the F/T board at 5" has '^5 +ft +1\.0\.0 +app +200' "$out"
check "discover exits 0 when all expected answer ($rc)" eq "$rc" 0
run $boards discover --expect 2,5,7
check "a missing board is reported" has 'board 7: MISSING' "$out"
check "with exit 3 ($rc)" eq "$rc" 3
run $boards set 2 skin-triangle 3 4 9 300
check "set skin-triangle" has 'threshold=9 drift_gain=300' "$out"
run $boards get 2 skin-triangle 3
check "get skin-triangle returns it" has 'triangle=3 shift=4 threshold=9 drift_gain=300' "$out"
run $boards set 5 ft-matrix 2 3 -1234
run $boards get 5 ft-matrix 2 3
check "set/get ft-matrix" has 'value=-1234' "$out"
run $boards set 5 tx-mode 3 2000
run $boards get 5 tx-mode
check "set/get F/T tx-mode" has 'mode=3 period_us=2000' "$out"
run $boards get 2 ft-tare 0
check "an F/T command to a skin board is refused (exit $rc)" has 'not supported' "$out"
check "with exit 5" eq "$rc" 5
run $boards get 9 tx-mode
check "no board at 9: a timeout, not a hang" has 'no reply from board 9' "$out"
check "with exit 4 ($rc)" eq "$rc" 4
run $boards save 2
check "save to NV" has 'Ack 2->host opcode=48' "$out"
kill "$(cat "$L/skin.pid")"
check "the board stopped" wait_for 5 not kill -0 "$(cat "$L/skin.pid")"
"$SKINWBC_BIN/boards/posix/skinwbc-skin-board" --address 2 --serial 100 --nv "$L/skin.nv" > "$L/skin2.log" 2>&1 &
restarted=$!
check "it starts again" wait_for 10 grep -q 'skin board: serial' "$L/skin2.log"
check "after a restart the board answers" wait_for 10 has '^2 +skin' "$($boards discover 2>&1)"
run $boards get 2 skin-triangle 3
check "and has its saved config" has 'threshold=9' "$out"
check "and says it came from NV" grep -q 'from NV' "$L/skin2.log"
kill $restarted
finish
