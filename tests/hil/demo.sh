#!/usr/bin/env bash
# The bench demo (make demo): in User-Mode Linux, two blank skin boards (the posix bootloader) on
# vcan0 get the skin firmware flashed over CAN, then stream their taxels; on vcan1 the simulated
# robot (MuJoCo, floating base, 8 motor boards, the SYNC master) and the host controller run scenario
# wall-push (chapter 6, Test 3) in lock step, with the live monitor; then the results table beside direct
# mode and the thesis, and where the plots are (build/results/demo/). About 2.5 min.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
B=${SKINWBC_BIN:-$root/build/host}
for x in boards/posix/skinwbc-posix-boot boards/posix/skinwbc-skin-board host/apps/motor_sim/skinwbc-motor-sim host/apps/controller/skinwbc-controller \
         host/apps/monitor/skinwbc-monitor host/apps/flash/skinwbc-flash host/tools/image/skinwbc-image host/sim/skinwbc-scenario; do
  [ -x "$B/$x" ] || { echo "demo: $B/$x not built (make build)" >&2; exit 2; }
done
out=${SKINWBC_DEMO_OUT:-$root/build/results/demo}
mkdir -p "$out"
echo "== skinwbc bench demo: booting User-Mode Linux with vcan0 and vcan1 (about 2 s)"
echo "   vcan0: skin boards 2 and 3, blank (bootloader only): flashed with the skin firmware over CAN"
echo "   vcan1: the robot (23-DoF humanoid on MuJoCo's ground, floating base) as motor boards 6-13,"
echo "          the simulator the lock step's clock (SYNC master); skinwbc-controller (FloatingTsid, following it, everything on DDS)"
boot="$B/boards/posix/skinwbc-posix-boot --board-type skin"
S=$root/boards/posix/stimuli
SKINWBC_BIN=$B SKINWBC_DEMO_OUT=$out "$here/skinwbc-bench" --vcans 2 --timeout 280 \
  --start "boot2=$boot --flash \$SKINWBC_BENCH_LOGS/b2.flash --address 2 -- --address 2 --serial 1002 --triangles 0x000F --stimulus $S/demo-skin-a.txt" \
  --start "boot3=$boot --flash \$SKINWBC_BENCH_LOGS/b3.flash --address 3 -- --address 3 --serial 1003 --triangles 0x0022 --stimulus $S/demo-skin-b.txt" \
  -- "$here/demo-inner.sh"
rc=$?
[ $rc -eq 0 ] && echo "== demo done: the bench shut down cleanly" || echo "== demo FAILED ($rc)"
exit $rc
