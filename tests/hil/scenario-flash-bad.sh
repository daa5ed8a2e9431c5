#!/usr/bin/env bash
# HIL flash: bad images are refused and the board keeps running its version.
set -uo pipefail
source "$(dirname "$0")/flash-common.sh"
script_image 1.0.0 2000 "$L/good.bin"
$flash "$L/good.bin" --board 4 -q >/dev/null
check "the board runs 1.0.0" "wait_version 4 1.0.0"
script_image 2.0.0 2000 "$L/new.bin"
cp "$L/new.bin" "$L/flip.bin"; printf '\x55' | dd of="$L/flip.bin" bs=1 seek=500 conv=notrunc 2>/dev/null
$flash "$L/flip.bin" --board 4 -q 2>"$L/err"; rc=$?
check "a bit flip is refused (exit 3)" "[ $rc -eq 3 ] && grep -q 'payload CRC mismatch' $L/err"
head -c 1000 "$L/new.bin" > "$L/short.bin"
$flash "$L/short.bin" --board 4 -q 2>"$L/err"; rc=$?
check "a truncated image is refused (exit 3)" "[ $rc -eq 3 ] && grep -q truncated $L/err"
$image --type ft --version 2.0.0 --posix "$L/s-2.0.0.sh" -o "$L/ft.bin" >/dev/null
$flash "$L/ft.bin" --board 4 -q 2>"$L/err"; rc=$?
check "an image for another board type is refused (exit 5)" "[ $rc -eq 5 ] && grep -q 'is a skin board, the image is for ft' $L/err"
head -c $((9 << 20)) /dev/zero > "$L/huge"
$image --type skin --version 2.0.0 --posix "$L/huge" -o "$L/huge.bin" >/dev/null
$flash "$L/huge.bin" --board 4 -q >"$L/out" 2>&1; rc=$?
check "an oversize image is refused by the board (exit 6)" "[ $rc -eq 6 ] && grep -q 'too large' $L/out"
check "the board still runs 1.0.0" "wait_version 4 1.0.0"
finish
