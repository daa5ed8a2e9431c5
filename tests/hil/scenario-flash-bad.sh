#!/usr/bin/env bash
# HIL flash: bad images are refused, each with its exit status and reason, and the board keeps
# running its version.
source "$(dirname "$0")/flash-common.sh"
script_image 1.0.0 2000 "$L/good.bin"
$flash "$L/good.bin" --board 4 -q > /dev/null
check "the board runs 1.0.0" wait_version 4 1.0.0
script_image 2.0.0 2000 "$L/new.bin"
cp "$L/new.bin" "$L/flip.bin"
printf '\x55' | dd of="$L/flip.bin" bs=1 seek=500 conv=notrunc 2> /dev/null
refused() {  # refused IMAGE EXIT REGEX: flashing IMAGE exits EXIT with REGEX in its output
  local rc=0
  $flash "$1" --board 4 -q > "$L/out" 2>&1 || rc=$?
  [ "$rc" -eq "$2" ] && grep -Eq "$3" "$L/out" || { echo "exit $rc: $(tail -n 2 "$L/out")"; return 1; }
}
check "a bit flip is refused (exit 3)" refused "$L/flip.bin" 3 'payload CRC mismatch'
head -c 1000 "$L/new.bin" > "$L/short.bin"
check "a truncated image is refused (exit 3)" refused "$L/short.bin" 3 truncated
$image --type ft --version 2.0.0 --posix "$L/s-2.0.0.sh" -o "$L/ft.bin" > /dev/null
check "an image for another board type is refused (exit 5)" refused "$L/ft.bin" 5 'is a skin board, the image is for ft'
head -c $((9 << 20)) /dev/zero > "$L/huge"
$image --type skin --version 2.0.0 --posix "$L/huge" -o "$L/huge.bin" > /dev/null
check "an oversize image is refused by the board, which names its slot's size (exit 6)" refused "$L/huge.bin" 6 'too large for the slot: the image is [0-9]+ bytes, the slot holds 8388608'
check "the board still runs 1.0.0" wait_version 4 1.0.0
finish
