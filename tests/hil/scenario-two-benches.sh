#!/usr/bin/env bash
# HIL: two benches at once, each with its own UML guest, vcan and boards.
set -uo pipefail
: "${SKINWBC_BIN:?}"
here=$(cd "$(dirname "$0")" && pwd)
B=$SKINWBC_BIN
run() {
  "$here/skinwbc-bench" --timeout 90 --start "skin=$B/boards/posix/skinwbc-skin-board --address $1 --serial $1" \
    -- "$B/host/apps/boards/skinwbc-boards" discover --expect "$1"
}
run 3 > /tmp/bench-a.$$ 2>&1 & a=$!
run 4 > /tmp/bench-b.$$ 2>&1 & b=$!
wait $a; ra=$?; wait $b; rb=$?
cat /tmp/bench-a.$$ /tmp/bench-b.$$
ok=0
[ $ra -eq 0 ] && grep -Eq '^3 +skin' /tmp/bench-a.$$ && ! grep -Eq '^4 +skin' /tmp/bench-a.$$ || ok=1
[ $rb -eq 0 ] && grep -Eq '^4 +skin' /tmp/bench-b.$$ && ! grep -Eq '^3 +skin' /tmp/bench-b.$$ || ok=1
rm -f /tmp/bench-a.$$ /tmp/bench-b.$$
left=$(pgrep -f 'linux.uml.*skinwbc-uml' | wc -l)
[ "$left" -eq 0 ] || { echo "FAIL: $left UML processes left behind"; ok=1; }
[ $ok -eq 0 ] && echo "1 passed, 0 failed" || echo "0 passed, 1 failed"
exit $ok
