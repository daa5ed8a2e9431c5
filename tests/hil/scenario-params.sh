#!/usr/bin/env bash
# HIL: discovery, a parameter set/get round trip, errors, and NV persistence across a board restart.
set -uo pipefail
: "${SKINWBC_BIN:?}" "${SKINWBC_BENCH_LOGS:?}"
boards=$SKINWBC_BIN/host/apps/boards/skinwbc-boards
fails=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fails=$((fails + 1)); fi; }

out=$($boards discover --expect 2,5); rc=$?
echo "$out"
check "discover finds the skin board at 2" "grep -Eq '^2 +skin +1\.0\.0 +app +100' <<<\"\$out\""
check "discover finds the F/T board at 5" "grep -Eq '^5 +ft +1\.0\.0 +app +200' <<<\"\$out\""
check "discover exits 0 when all expected answer" "[ $rc -eq 0 ]"
out=$($boards discover --expect 2,5,7); rc=$?
check "a missing board is reported" "grep -q 'board 7: MISSING' <<<\"\$out\" && [ $rc -eq 3 ]"

check "set skin-triangle" "$boards set 2 skin-triangle 3 4 9 300 | grep -q 'threshold=9 drift_gain=300'"
check "get skin-triangle returns it" "$boards get 2 skin-triangle 3 | grep -q 'triangle=3 shift=4 threshold=9 drift_gain=300'"
check "set/get ft-matrix" "$boards set 5 ft-matrix 2 3 -1234 >/dev/null && $boards get 5 ft-matrix 2 3 | grep -q 'value=-1234'"
check "set/get F/T tx-mode" "$boards set 5 tx-mode 3 2000 >/dev/null && $boards get 5 tx-mode | grep -q 'mode=3 period_us=2000'"
$boards get 2 ft-tare 0 2>/tmp/err.$$; rc=$?
check "an F/T command to a skin board is refused" "[ $rc -eq 5 ] && grep -q 'not supported' /tmp/err.$$"
$boards get 9 tx-mode 2>/tmp/err.$$; rc=$?
check "no board at 9: a timeout, not a hang" "[ $rc -eq 4 ] && grep -q 'no reply from board 9' /tmp/err.$$"
rm -f /tmp/err.$$

check "save to NV" "$boards save 2 | grep -q 'Ack 2->host opcode=48'"
kill "$(cat "$SKINWBC_BENCH_LOGS/skin.pid")"; sleep 0.3
"$SKINWBC_BIN/boards/posix/skinwbc-skin-board" --address 2 --serial 100 --nv "$SKINWBC_BENCH_LOGS/skin.nv" \
  >"$SKINWBC_BENCH_LOGS/skin2.log" 2>&1 &
restarted=$!; sleep 0.5
check "after a restart the board has its saved config" "$boards get 2 skin-triangle 3 | grep -q 'threshold=9'"
check "and says it came from NV" "grep -q 'from NV' $SKINWBC_BENCH_LOGS/skin2.log"
kill $restarted; wait $restarted 2>/dev/null
echo "$((13 - fails)) passed, $fails failed"
[ $fails -eq 0 ]
