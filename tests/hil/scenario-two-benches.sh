#!/usr/bin/env bash
# HIL: two benches at once, each with its own UML guest, vcan and boards; neither sees the other's
# board, and neither leaves its guest behind (this script's own guests only: another test's may run).
source "$(dirname "$0")/lib.sh"
: "${SKINWBC_BIN:?}"
here=$(cd "$(dirname "$0")" && pwd)
B=$SKINWBC_BIN
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() {  # run ADDRESS: a bench with one skin board at ADDRESS, its guest's dir under $tmp
  TMPDIR=$tmp/$1 "$here/skinwbc-bench" --timeout 90 --start "skin=$B/boards/posix/skinwbc-skin-board --address $1 --serial $1" \
    -- "$B/host/apps/boards/skinwbc-boards" discover --expect "$1"
}
mkdir -p "$tmp/3" "$tmp/4"
run 3 > "$tmp/a.out" 2>&1 &
a=$!
run 4 > "$tmp/b.out" 2>&1 &
b=$!
ra=0 rb=0
wait $a || ra=$?
wait $b || rb=$?
cat "$tmp/a.out" "$tmp/b.out"
check "bench A passed ($ra)" eq "$ra" 0
check "bench B passed ($rb)" eq "$rb" 0
check "bench A found its board 3" grep -Eq '^3 +skin' "$tmp/a.out"
check "and not B's" not grep -Eq '^4 +skin' "$tmp/a.out"
check "bench B found its board 4" grep -Eq '^4 +skin' "$tmp/b.out"
check "and not A's" not grep -Eq '^3 +skin' "$tmp/b.out"
ours() { pgrep -f "linux.uml.*$tmp" | wc -l; }
check "no UML process of these benches left behind ($(ours))" eq "$(ours)" 0
finish
