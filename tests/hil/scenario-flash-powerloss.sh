#!/usr/bin/env bash
# HIL flash: power cuts at chosen byte offsets of a transfer, spread over its erase, program,
# verify and commit (SKINWBC_POWER_CUT in skinwbc-posix-boot: the board dies inside that operation,
# leaving a part-erased slot, a torn page or a torn metadata record). Each cut must land inside the
# transfer (the board says where), and after it the board boots the old image (no brick: the new
# one is never committed whole), and a clean flash then succeeds. The offsets are spread over each
# operation, one in each of its equal parts, where in it drawn from a seeded generator
# (SKINWBC_POWER_CUT_SEED, printed).
source "$(dirname "$0")/flash-common.sh"
seed=${SKINWBC_POWER_CUT_SEED:-20261217}
need_int "the power cuts' seed" "$seed"
echo "power cuts: seed $seed (SKINWBC_POWER_CUT_SEED)"
RANDOM=$seed
script_image 1.0.0 12000 "$L/a.bin"
script_image 2.0.0 12000 "$L/b.bin"
size=$(stat -c %s "$L/b.bin")
$flash "$L/a.bin" --board 4 -q > /dev/null
check "starts on 1.0.0" wait_version 4 1.0.0
cuts=()
spread() {  # spread KIND N BYTES: N cuts of KIND, the i-th in the i-th N-th of BYTES
  local i
  for ((i = 0; i < $2; ++i)); do cuts+=("$1:$(((i * $3 + RANDOM * $3 / 32768) / $2))"); done
}
spread erase 3 "$size"  # 14 cuts, 6-7 s each (were 21: 5, 7, 4, 5; ctest's time went to iCub's wall-push over vcan)
spread program 4 "$size"
spread verify 2 "$size"
spread commit 5 16  # of the 16-byte metadata record: its torn writes the most delicate
echo "the cuts: ${cuts[*]}"
restart() {  # restart [CUT]: the board's power back, armed with CUT if given
  SKINWBC_POWER_CUT=${1:-} $(boot_cmd 4) >> "$L/boot4.log" 2>&1 &
  echo $! > "$L/boot4.pid"
}
inside=0 old=0
for cut in "${cuts[@]}"; do
  kill -9 "$(cat "$L/boot4.pid")"
  restart "$cut"
  wait_version 4 1.0.0 || echo "cut $cut: the armed board did not come up on 1.0.0"
  lines=$(wc -l < "$L/boot4.log")
  # The flash, and again if it gives up before the cut (an ack timed out on the slow bench; the
  # board stays armed): at most 3 times. Its output goes to flash-cuts.log.
  tries=0
  start_flash() {
    $flash "$L/b.bin" --board 4 -q --timeout-ms 1500 >> "$L/flash-cuts.log" 2>&1 &
    fl=$! tries=$((tries + 1))
  }
  start_flash
  # The cut, as the board says it, and not the end of the run: inside this transfer.
  said() { tail -n +"$((lines + 1))" "$L/boot4.log" | grep 'power cut:' | head -n 1; }
  cut_said() { [ -n "$(said)" ]; }
  cut_or_again() {
    cut_said && return 0
    if ! kill -0 "$fl" 2> /dev/null && ((tries < 3)); then
      echo "cut $cut: the flash ended before the cut (try $tries: $(tail -n 1 "$L/flash-cuts.log")); flashing again"
      start_flash
    fi
    return 1
  }
  wait_for 30 cut_or_again || echo "cut $cut: the board said no cut in 30 s"
  kill "$fl" 2> /dev/null || echo "cut $cut: the flash had ended"
  if wait "$fl" 2> /dev/null; then echo "cut $cut: the flash completed"; fi
  s=$(said)
  echo "cut ${cut}: ${s:-no cut}"
  [[ $s == *"power cut: ${cut%%:*} at byte ${cut#*:} "* ]] && inside=$((inside + 1))
  restart  # power back, unarmed
  if wait_version 4 1.0.0; then old=$((old + 1)); else echo "cut $cut: the board runs '$(version_of 4)' after it"; fi
done
n=${#cuts[@]}
check "$n cuts, each inside its transfer ($inside)" eq "$inside" "$n"
check "after each, the board boots the old image ($old of $n)" eq "$old" "$n"
check "a clean flash after them succeeds" $flash "$L/b.bin" --board 4 -q
check "and runs the new image" wait_version 4 2.0.0
finish
