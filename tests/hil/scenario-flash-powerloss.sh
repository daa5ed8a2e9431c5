#!/usr/bin/env bash
# HIL flash: the board process is killed at 20 random points while it is being flashed. After each
# restart it boots a valid image (no brick), and a re-flash succeeds.
set -uo pipefail
source "$(dirname "$0")/flash-common.sh"
script_image 1.0.0 12000 "$L/a.bin"
script_image 2.0.0 12000 "$L/b.bin"
$flash "$L/a.bin" --board 4 -q >/dev/null
check "starts on 1.0.0" "wait_version 4 1.0.0"
bricks=0 reflash_fail=0
for i in $(seq 20); do
  pid=$(cat "$L/boot4.pid")
  $flash "$L/b.bin" --board 4 -q --timeout-ms 1500 >/dev/null 2>&1 &
  fl=$!
  sleep "0.$((RANDOM % 15))"
  kill -9 "$pid" 2>/dev/null  # power cut
  wait $fl 2>/dev/null
  $(boot_cmd 4) >>"$L/boot4.log" 2>&1 &   # power back
  echo $! > "$L/boot4.pid"
  v=""
  for _ in $(seq 25); do v=$(version_of 4); [ -n "$v" ] && break; sleep 0.2; done
  if [ "$v" != 1.0.0 ] && [ "$v" != 2.0.0 ]; then bricks=$((bricks + 1)); echo "cut $i: board runs '$v'"; fi
  $flash "$L/a.bin" --board 4 -q >/dev/null 2>&1 || reflash_fail=$((reflash_fail + 1))
done
check "20 power cuts, 0 bricks" "[ $bricks -eq 0 ]"
check "a re-flash succeeded after every cut" "[ $reflash_fail -eq 0 ] && wait_version 4 1.0.0"
finish
