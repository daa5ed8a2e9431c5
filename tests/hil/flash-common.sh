# Shared by the flash scenarios: images and helpers. Needs SKINWBC_BIN and SKINWBC_BENCH_LOGS.
B=$SKINWBC_BIN
L=$SKINWBC_BENCH_LOGS
flash=$B/host/apps/flash/skinwbc-flash
image=$B/host/tools/image/skinwbc-image
boards=$B/host/apps/boards/skinwbc-boards
fails=0 passes=0
check() { if eval "$2"; then echo "ok   $1"; passes=$((passes + 1)); else echo "FAIL $1"; fails=$((fails + 1)); fi; }
finish() { echo "$passes passed, $fails failed"; [ $fails -eq 0 ]; }
# A real posix build of the skin board, as images of two versions.
real_images() {
  strip -o "$L/skin.exe" "$B/boards/posix/skinwbc-skin-board"
  $image --type skin --version 1.0.0 --posix "$L/skin.exe" -o "$L/v1.bin" >/dev/null
  $image --type skin --version 2.1.0 --posix "$L/skin.exe" -o "$L/v2.bin" >/dev/null
}
# A small posix "build": a script that runs the skin board, padded to SIZE bytes, at VERSION.
script_image() {  # script_image VERSION SIZE OUT
  { echo '#!/bin/sh'; echo "exec $B/boards/posix/skinwbc-skin-board \"\$@\""; head -c "$2" /dev/zero | tr '\0' '#'; echo; } > "$L/s-$1.sh"
  $image --type skin --version "$1" --posix "$L/s-$1.sh" -o "$3" >/dev/null
}
version_of() {  # version_of ADDRESS: what the running app reports
  $boards --timeout-ms 400 discover | awk -v a="$1" '$1 == a && $4 == "app" {print $3}'
}
wait_version() {  # wait_version ADDRESS VERSION: up to 5 s
  for _ in $(seq 25); do [ "$(version_of "$1")" = "$2" ] && return 0; sleep 0.2; done
  return 1
}
boot_cmd() {  # boot_cmd ADDRESS: the bootloader command line of a posix board
  echo "$B/boards/posix/skinwbc-posix-boot --flash $L/b$1.flash --board-type skin --address $1 -- --address $1 --serial $1"
}
