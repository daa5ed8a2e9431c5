#!/usr/bin/env bash
# HIL scenario wall-push (chapter 6, Test 3): MuJoCo's floating robot (skinwbc-motor-sim --plant
# mujoco --scene wall-push) as the motor boards on CAN, skinwbc-controller running FloatingTsid
# with control.script in lock step (host/sim/scenarios/controllers/controller-wall-push.yaml). Scored from the
# simulator's truth as direct mode scores itself (skinwbc-scenario score-wall-push); its hil
# metrics checked against their baselines (host/sim/scenarios/wall-push.yaml, hil.metrics); direct
# mode over the same time printed beside them.
# Run as `skinwbc-scenario wall-push --mode hil --run nominal|lossy|sim-master`.
# Usage (inside the bench): SKINWBC_HIL_RUN=nominal|lossy|sim-master scenario-wall-push.sh SECONDS. lossy: the
# motor boards lose 5 % of the frames they receive (skinwbc-motor-sim --drop 0.05: torque commands
# and SYNCs). sim-master: the simulator is the clock (--sync-master, the controller --mode follow).
# Writes $SKINWBC_RESULTS/NAME-hil[-lossy|-sim-master].json (NAME the file's, wall-push-hil.json) if set
# and every check passed.
source "$(dirname "$0")/scenario-common.sh"
: "${SKINWBC_BIN:?}"
seconds=${1:-9} run=${SKINWBC_HIL_RUN:?the hil run: nominal, lossy or sim-master}
S=$SKINWBC_BIN/host/sim/skinwbc-scenario
SCN=${SKINWBC_SCENARIO:-wall-push}  # the scenario file
if rescoring; then
  restarted
else
  started script "$seconds"
  simulate_until "$end"
fi
grep -E 'controller: (state|script)' "$L/controller.log"
grep 'sync-timeouts' "$L/controller.log" | tail -n 1
tail -n 1 "$L/motor.log"
score_floating wall-push
dropped=0
if [ "$run" = lossy ]; then
  tail -n 5 "$L/motor.log" > "$L/motor-tail.log"  # (no process substitution: the guest has no /dev/fd)
  dropped=$(field "frames the motor boards dropped" '.* \([0-9]*\) frames dropped.*' "$L/motor-tail.log")
  # The controller's timeouts are the SYNCs lost, and answers later than its rt.sync_timeout_ms (a
  # slow machine: the run's fault is then more than the 5 % asked for).
  syncs=$(field "SYNCs the motor boards dropped" '.* frames dropped (\([0-9]*\) SYNCs).*' "$L/motor-tail.log")
  grep 'sync-timeouts' "$L/controller.log" | tail -n 1 > "$L/controller-tail.log"
  timeouts=$(field "the controller's sync timeouts" '.*sync-timeouts=\([0-9]*\).*' "$L/controller-tail.log")
  echo "lock step: $timeouts sync timeouts, $syncs SYNCs lost, $((timeouts > syncs ? timeouts - syncs : 0)) not (the start-up's, or answers later than the timeout)"
fi
# The run's metrics, for its hil.metrics: the scorer's, the final force's error, the base's drop,
# the frames lost.
push=$("$S" "$SCN" --get references.push_N)
ff=$(json_num "$hj" final_force_N)
{ printf '{"%s": {' "$run"; tr -d '\n' < "$hj" | sed 's/^{//; s/}[[:space:]]*$//'
  printf ', "final_force_error_N": %s, "base_drop_mm": %s, "frames_dropped": %s}}\n' "$(awk -v f="$ff" -v p="$push" 'BEGIN { d = f + p; printf "%.4f", d < 0 ? -d : d }')" \
    "$(base_drop_mm "$L/truth-scored.csv")" "$dropped"; } > "$L/hil-metrics.json"
score_file "$L/hil-metrics.json"
hf=$(json_num "$L/hil-metrics.json" force_rmse_N)
hc=$(json_num "$L/hil-metrics.json" com_rmse_mm)
df=- dc=-  # direct mode over the same time, beside (not asserted; not rerun when rescoring)
if ! rescoring; then
  "$S" "$SCN" --only equality --duration "$seconds" --out "$L/direct" > "$L/direct.txt"
  dj=$L/direct/$("$S" "$SCN" --get results).json
  df=$(metric "$dj" equality force_rmse_N)
  dc=$(metric "$dj" equality com_rmse_mm)
fi
echo "wall-push ($run) over ${seconds} s: hil force RMSE ${hf} N, COM RMSE ${hc} mm; direct ${df} N, ${dc} mm (leg odometry here, the true base there)"
check_hil "$run" "$L/hil-metrics.json"
if [ "$run" = sim-master ]; then
  check "the simulator was the SYNC master" grep -q 'the SYNC master' "$L/motor.log"
  check "the controller followed it" grep -q 'following the SYNC master' "$L/controller.log"
fi
if [ -n "${SKINWBC_RESULTS:-}" ] && [ "$fail" -eq 0 ] && ! rescoring; then
  tag=$("$S" "$SCN" --get name)-hil  # wall-push-hil, icub-wall-push-mujoco-hil
  [ "$run" = nominal ] || tag=$tag-$run
  mkdir -p "$SKINWBC_RESULTS"
  provenance "$hj" "$SKINWBC_RESULTS/$tag.json"
  cp "$L/truth-scored.csv" "$SKINWBC_RESULTS/$tag-truth.csv"
  for k in force com; do cp "$L/results/wall-push-hil-$k.svg" "$SKINWBC_RESULTS/$tag-$k.svg"; done
  echo "wrote $SKINWBC_RESULTS/$tag.json"
fi
finish
