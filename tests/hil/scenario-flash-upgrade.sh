#!/usr/bin/env bash
# HIL flash: a blank board gets version 1 (a real posix build), then version 2.1.0 into its other
# slot, reports it after the reboot, and a rollback brings 1.0.0 back. A dry run writes nothing.
source "$(dirname "$0")/flash-common.sh"
real_images
out=$($flash "$L/v1.bin" --board 4 -q)
echo "$out"
check "a blank board takes version 1" has '^4 .* 1\.0\.0 .* ok$' "$out"
check "and runs it" wait_version 4 1.0.0
out=$($flash "$L/v2.bin" --board 4 --dry-run)
echo "$out"
check "a dry run writes nothing" has 'dry run: nothing written' "$out"
check "the board still runs 1.0.0" wait_version 4 1.0.0
out=$($flash "$L/v2.bin" --board 4 -q)
echo "$out"
check "upgrade to 2.1.0 verifies and commits" has '^4 .* 2\.1\.0 .* ok$' "$out"
check "the board reports 2.1.0 after the reboot" wait_version 4 2.1.0
$flash --rollback --board 4 -q > /dev/null
check "a rollback brings 1.0.0 back" wait_version 4 1.0.0
finish
