#!/usr/bin/env bash
# HIL flash: three boards at once on one bus.
source "$(dirname "$0")/flash-common.sh"
script_image 3.0.0 30000 "$L/p.bin"
out=$($flash "$L/p.bin" -b 4 -b 5 -b 6 -q)
echo "$out"
for a in 4 5 6; do check "board $a flashed" has "^$a .* 3\.0\.0 .* ok$" "$out"; done
for a in 4 5 6; do check "board $a runs 3.0.0" wait_version $a 3.0.0; done
finish
