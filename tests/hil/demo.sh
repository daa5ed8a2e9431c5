#!/usr/bin/env bash
# The bench demo (make demo): in User-Mode Linux, two skin boards and an F/T board (posix builds of
# the firmware) on vcan0, the simulated robot's 8 motor boards on vcan1, and the host controller
# holding the humanoid with TSID in lock step; the live decoded stream of vcan0 (each message at most
# every 0.5 s), its bus load every 2 s, and the controller's and the robot's status, for about 10 s.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
B=${SKINWBC_BIN:-$root/build/host}
S=$root/boards/posix/stimuli
seconds=${DEMO_SECONDS:-10}
for x in boards/posix/skinwbc-skin-board boards/posix/skinwbc-ft-board host/apps/motor_sim/skinwbc-motor-sim host/apps/controller/skinwbc-controller \
         host/apps/monitor/skinwbc-monitor; do
  [ -x "$B/$x" ] || { echo "demo: $B/$x not built (make build)" >&2; exit 2; }
done
echo "== skinwbc bench demo: booting User-Mode Linux with vcan0 and vcan1 (about 2 s)"
echo "   boards: skin 2 (forearm, presses walking across 4 triangles), skin 3 (a long press), F/T 5 (strain ramp)"
echo "   robot: 23-DoF humanoid, base fixed, arms forward; motor boards 6-13 (simulated) on vcan1;"
echo "          skinwbc-controller (TSID, SYNC master at 100 Hz, everything on DDS)"
"$here/skinwbc-bench" --vcans 2 --timeout 120 \
  --start "skin-a=$B/boards/posix/skinwbc-skin-board --address 2 --serial 1002 --triangles 0x000F --stimulus $S/demo-skin-a.txt" \
  --start "skin-b=$B/boards/posix/skinwbc-skin-board --address 3 --serial 1003 --triangles 0x0022 --stimulus $S/demo-skin-b.txt" \
  --start "ft=$B/boards/posix/skinwbc-ft-board --address 5 --serial 2005 --stimulus $S/demo-ft.txt" \
  --start "motor=$B/host/apps/motor_sim/skinwbc-motor-sim --can vcan1 --addresses 6,7,8,9,10,11,12,13 --watchdog-ms 100 --arms-forward" \
  --start "controller=$B/host/apps/controller/skinwbc-controller $here/controller-demo.yaml" \
  -- bash -c "echo '== boards on the bus:'; $B/host/apps/boards/skinwbc-boards discover --expect 2,3,5 || exit 1;
              echo '== live stream for $seconds s (each message at most every 0.5 s; bus load every 2 s):';
              $B/host/apps/candump/skinwbc-candump --can vcan0 --seconds $seconds --throttle-ms 500 --stats-every 2 --stats;
              echo '== the DDS side, as skinwbc-monitor shows it:'; $B/host/apps/monitor/skinwbc-monitor --seconds 4 --interval 3.9 --plain 2>/dev/null | head -n 30;
              echo '== controller:'; grep -E 'controller: (state|t=)' \$SKINWBC_BENCH_LOGS/controller.log | tail -n 2;
              echo '== robot:'; grep 'max |q' \$SKINWBC_BENCH_LOGS/motor.log | tail -n 1;
              grep -q 'state normal' \$SKINWBC_BENCH_LOGS/controller.log || { echo 'the controller never reached normal control'; exit 1; }"
rc=$?
[ $rc -eq 0 ] && echo "== demo done: the bench shut down cleanly" || echo "== demo FAILED ($rc)"
exit $rc
