#!/usr/bin/env bash
# HIL flash: the board's CAN layer drops 5 % of the frames it receives; the flash still completes
# and verifies. (A 30 KiB posix image: at 5 % loss in UML a 355 KiB build takes minutes, see docs.)
source "$(dirname "$0")/flash-common.sh"
script_image 1.0.0 30000 "$L/lossy.bin"
out=$($flash "$L/lossy.bin" --board 4 -q)
echo "$out"
check "flashing over a 5 % lossy bus completes and verifies" has '^4 .* 1\.0\.0 .* ok$' "$out"
rewinds=$(awk '$1 == 4 { print $7 }' <<< "$out")
need_int "board 4's rewinds" "$rewinds"
check "lost frames were resent (rewinds $rewinds > 0)" lt 0 "$rewinds"
check "the board runs it" wait_version 4 1.0.0
finish
