#!/usr/bin/env bash
# HIL flash: power cuts at chosen byte offsets of a transfer, spread over its erase, program,
# verify and commit (SKINWBC_POWER_CUT in skinwbc-posix-boot: the board dies inside that operation,
# leaving a part-erased slot, a torn page or a torn metadata record). Each cut must land inside the
# transfer (the board says where), and after it the board boots the old image (no brick: the new
# one is never committed whole), and a clean flash then succeeds. The offsets are drawn from a
# seeded generator (SKINWBC_POWER_CUT_SEED, printed) between 0 and the image's size.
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
for _ in 1 2 3 4 5; do cuts+=("erase:$((RANDOM * size / 32768))"); done
for _ in 1 2 3 4 5 6 7; do cuts+=("program:$((RANDOM * size / 32768))"); done
for _ in 1 2 3 4; do cuts+=("verify:$((RANDOM * size / 32768))"); done
for n in 0 4 8 12 15; do cuts+=("commit:$n"); done  # of the 16-byte metadata record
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
  if $flash "$L/b.bin" --board 4 -q --timeout-ms 1500 > /dev/null 2>&1; then echo "cut $cut: the flash completed"; fi
  # The cut, as the board said it, and not the end of the run: inside this transfer.
  said=$(tail -n +"$((lines + 1))" "$L/boot4.log" | grep 'power cut:' | head -n 1) || said=
  echo "cut ${cut}: ${said:-no cut}"
  [[ $said == *"power cut: ${cut%%:*} at byte ${cut#*:} "* ]] && inside=$((inside + 1))
  wait_for 5 not kill -0 "$(cat "$L/boot4.pid")" 2> /dev/null
  restart  # power back, unarmed
  wait_version 4 1.0.0 && old=$((old + 1)) || echo "cut $cut: the board runs '$(version_of 4)' after it"
done
n=${#cuts[@]}
check "$n cuts, each inside its transfer ($inside)" eq "$inside" "$n"
check "after each, the board boots the old image ($old of $n)" eq "$old" "$n"
check "a clean flash after them succeeds" $flash "$L/b.bin" --board 4 -q
check "and runs the new image" wait_version 4 2.0.0
finish
