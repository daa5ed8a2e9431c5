#!/usr/bin/env bash
# make demo, inside the bench (tests/hil/demo.sh): flash, then wall-push over vcan1 with the
# live monitor, then the results.
set -uo pipefail
: "${SKINWBC_BENCH_LOGS:?}" "${SKINWBC_BIN:?}" "${SKINWBC_DEMO_OUT:?}"
B=$SKINWBC_BIN L=$SKINWBC_BENCH_LOGS out=$SKINWBC_DEMO_OUT
here=$(cd "$(dirname "$0")" && pwd)
seconds=9
echo "== boards on vcan0: blank, in their bootloaders:"
sleep 0.5
cat "$L/boot2.log" "$L/boot3.log"
echo "== flashing the skin firmware (a posix build, $(stat -c %s "$B/boards/posix/skinwbc-skin-board") bytes) into boards 2 and 3 over CAN:"
strip -o "$L/skin.exe" "$B/boards/posix/skinwbc-skin-board"
$B/host/tools/image/skinwbc-image --type skin --version 1.0.0 --posix "$L/skin.exe" -o "$L/skin.bin" > /dev/null || exit 1
$B/host/apps/flash/skinwbc-flash "$L/skin.bin" -b 2 -b 3 || exit 1
sleep 1
echo "== boards on vcan0 now (the flashed app, streaming taxels):"
for k in 1 2 3 4 5; do $B/host/apps/boards/skinwbc-boards discover --expect 2,3 > "$L/discover.txt" 2>&1 && grep -q ' app ' "$L/discover.txt" && break; sleep 1; done
cat "$L/discover.txt"
$B/host/apps/candump/skinwbc-candump --can vcan0 --seconds 2 --throttle-ms 1000 --stats | tail -n 6
echo "== scenario wall-push over vcan1: the right hand pushes 20 N on a wall, the COM shifts 3 cm towards it and back ($seconds s simulated)"
# The simulator is the lock step's clock (SYNC master); the controller follows its SYNCs.
$B/host/apps/motor_sim/skinwbc-motor-sim --can vcan1 --addresses 6,7,8,9,10,11,12,13 --watchdog-ms 500 --plant mujoco --scene wall-push \
  --motor-cutoff-hz 0 --truth "$L/truth.csv" --sync-master > "$L/motor.log" 2>&1 & motor=$!
$B/host/apps/controller/skinwbc-controller "$here/controller-demo.yaml" --mode follow > "$L/controller.log" 2>&1 & controller=$!
stop() { kill "$controller" "$motor" 2>/dev/null; wait "$controller" "$motor" 2>/dev/null; }
trap stop EXIT
for _ in $(seq 60); do grep -q 'script started' "$L/controller.log" && break; sleep 0.5; done
cycle=$(grep -o 'script started at cycle [0-9]*' "$L/controller.log" | head -n 1 | awk '{print $NF}')
[ -n "$cycle" ] || { echo "the controller never started its script:"; tail -n 5 "$L/controller.log"; exit 1; }
end=$(awk -v c="$cycle" -v s="$seconds" 'BEGIN { printf "%.3f", c * 1e-3 + s }')
shown=0
for i in $(seq 600); do
  last=$(tail -n 1 "$L/truth.csv" 2>/dev/null | cut -d, -f1)
  awk -v t="${last:-0}" -v e="$end" 'BEGIN { exit !(t >= e) }' && break
  kill -0 "$controller" 2>/dev/null && kill -0 "$motor" 2>/dev/null || { echo "a process exited:"; tail -n 3 "$L/controller.log" "$L/motor.log"; exit 1; }
  if [ $((i % 20)) -eq 0 ]; then
    echo "progress: simulated ${last:-0} of $end s; $(grep 'controller: t=' "$L/controller.log" | tail -n 1 | sed 's/ wake-up.*compute/, compute/')"
  fi
  if [ $shown -eq 0 ] && awk -v t="${last:-0}" -v c="$cycle" 'BEGIN { exit !(t >= c * 1e-3 + 4) }'; then
    echo "== the live monitor (DDS), 4 s into the script, as skinwbc-monitor shows it:"
    $B/host/apps/monitor/skinwbc-monitor --seconds 3 --interval 2.9 --plain 2>/dev/null | head -n 24
    shown=1
  fi
  sleep 0.5
done
stop
trap - EXIT
grep -E 'controller: (state|script)' "$L/controller.log"
echo "== results (the simulator's truth, scored as direct mode scores itself):"
awk -F, -v e="$end" 'NR == 1 || $1 <= e' "$L/truth.csv" > "$out/wall-push-demo-truth.csv"
$B/host/sim/skinwbc-scenario score-wall-push --truth "$out/wall-push-demo-truth.csv@$cycle" --out "$out" > "$L/hil.txt" 2>/dev/null || exit 1
mkdir -p "$L/direct"
$B/host/sim/skinwbc-scenario wall-push --only equality --duration "$seconds" --out "$L/direct" > "$L/direct.txt" 2>/dev/null || exit 1
dnum() { printf '%.4f' "$(grep -o "\"$1\": [-0-9.e]*" "$L/direct/wall-push-mujoco.json" | head -n 1 | awk '{print $2}')"; }
num() { grep -o "$2 [-0-9.]*" "$1" | head -n 1 | awk '{print $NF}'; }
printf '%-34s %16s %16s %12s\n' "wall-push, $seconds s" "force RMSE (N)" "COM RMSE (mm)" "final (N)"
printf '%-34s %16s %16s %12s\n' "over vcan (boards, lock step)" "$(num "$L/hil.txt" 'force RMSE')" "$(num "$L/hil.txt" 'COM RMSE')" "$(num "$L/hil.txt" 'final force')"
printf '%-34s %16s %16s %12s\n' "direct mode (MuJoCo, true base)" "$(dnum force_rmse_N)" "$(dnum com_rmse_mm)" "-20 asked"
printf '%-34s %16s %16s %12s\n' "thesis (Test 3, §6.4.4)" "0.01" "0.6" ""
mv "$out/wall-push-hil.json" "$out/wall-push-demo.json"
mv "$out/wall-push-hil-force.svg" "$out/wall-push-demo-force.svg"
mv "$out/wall-push-hil-com.svg" "$out/wall-push-demo-com.svg"
echo "plots: $out/wall-push-demo-force.svg, $out/wall-push-demo-com.svg; data: $out/wall-push-demo.json, $out/wall-push-demo-truth.csv"
