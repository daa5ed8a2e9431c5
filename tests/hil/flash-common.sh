# Shared by the flash scenarios: the shell tests' library, images and helpers. Needs SKINWBC_BIN and
# SKINWBC_BENCH_LOGS.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
B=${SKINWBC_BIN:?}
L=${SKINWBC_BENCH_LOGS:?}
flash=$B/host/apps/flash/skinwbc-flash
image=$B/host/tools/image/skinwbc-image
boards=$B/host/apps/boards/skinwbc-boards
# has REGEX TEXT: TEXT has a line matching the extended REGEX.
has() { grep -Eq "$1" <<< "$2"; }
# A real posix build of the skin board, as images of two versions.
real_images() {
  strip -o "$L/skin.exe" "$B/boards/posix/skinwbc-skin-board"
  $image --type skin --version 1.0.0 --posix "$L/skin.exe" -o "$L/v1.bin" > /dev/null
  $image --type skin --version 2.1.0 --posix "$L/skin.exe" -o "$L/v2.bin" > /dev/null
}
# A small posix "build": a script that runs the skin board, padded to SIZE bytes, at VERSION.
script_image() {  # script_image VERSION SIZE OUT
  { echo '#!/bin/sh'; echo "exec $B/boards/posix/skinwbc-skin-board \"\$@\""; head -c "$2" /dev/zero | tr '\0' '#'; echo; } > "$L/s-$1.sh"
  $image --type skin --version "$1" --posix "$L/s-$1.sh" -o "$3" > /dev/null
}
version_of() {  # version_of ADDRESS: what the running app reports (nothing if none)
  local out
  out=$($boards --timeout-ms 400 discover 2> /dev/null) || out=
  awk -v a="$1" '$1 == a && $4 == "app" {print $3}' <<< "$out"
}
wait_version() {  # wait_version ADDRESS VERSION: up to 5 s
  local i
  for i in $(seq 25); do [ "$(version_of "$1")" = "$2" ] && return 0; sleep 0.2; done
  return 1
}
boot_cmd() {  # boot_cmd ADDRESS: the bootloader command line of a posix board
  echo "$B/boards/posix/skinwbc-posix-boot --flash $L/b$1.flash --board-type skin --address $1 -- --address $1 --serial $1"
}
