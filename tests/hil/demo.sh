#!/usr/bin/env bash
# The bench demo (make demo): two skin boards and an F/T board in User-Mode Linux on vcan0, the live
# decoded stream (each message at most every 0.5 s) and the bus load every 2 s, for about 10 s.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
B=${SKINWBC_BIN:-$root/build/host}
S=$root/boards/posix/stimuli
seconds=${DEMO_SECONDS:-10}
for t in skin ft; do
  [ -x "$B/boards/posix/skinwbc-$t-board" ] || { echo "demo: $B/boards/posix/skinwbc-$t-board not built (make build)" >&2; exit 2; }
done
echo "== skinwbc bench demo: booting User-Mode Linux with vcan0 (about 2 s)"
echo "   boards: skin 2 (forearm, presses walking across 4 triangles), skin 3 (a long press), F/T 5 (strain ramp)"
"$here/skinwbc-bench" --timeout 120 \
  --start "skin-a=$B/boards/posix/skinwbc-skin-board --address 2 --serial 1002 --triangles 0x000F --stimulus $S/demo-skin-a.txt" \
  --start "skin-b=$B/boards/posix/skinwbc-skin-board --address 3 --serial 1003 --triangles 0x0022 --stimulus $S/demo-skin-b.txt" \
  --start "ft=$B/boards/posix/skinwbc-ft-board --address 5 --serial 2005 --stimulus $S/demo-ft.txt" \
  -- bash -c "echo '== boards on the bus:'; $B/host/apps/boards/skinwbc-boards discover --expect 2,3,5 || exit 1;
              echo '== live stream for $seconds s (each message at most every 0.5 s; bus load every 2 s):';
              $B/host/apps/candump/skinwbc-candump --can vcan0 --seconds $seconds --throttle-ms 500 --stats-every 2 --stats"
rc=$?
[ $rc -eq 0 ] && echo "== demo done: the bench shut down cleanly" || echo "== demo FAILED ($rc)"
exit $rc
