#!/usr/bin/env bash
# HIL scenario forearm-force (§4.3.2): MuJoCo's robot (skinwbc-motor-sim --plant mujoco
# --scene forearm-rope, or forearm-bar for the parallel law) on CAN, its skin and F/T physics through the posix boards'
# own firmware, skinwbc-controller running control.force_law in lock step. Scored from the
# simulator's truth CSV as direct mode scores itself (skinwbc-scenario score-forearm-force); its
# hil metrics checked against their baselines (host/sim/scenarios/forearm-force.yaml, hil.metrics);
# direct mode over the same time printed beside them.
# Run as `skinwbc-scenario forearm-force --mode hil --run skin|no_skin|skin_reset|parallel`.
# Usage (inside the bench): SKINWBC_HIL_RUN=NAME scenario-forearm-force.sh MODE SECONDS LAW [FAULT [PUSH_AXIS]],
# MODE = skin or no_skin (the controller's config and the scene must match), LAW = feedforward,
# parallel or parallel-normal (direction: normal), FAULT = none or skin-reset, PUSH_AXIS the
# skin's outward normal at the touch in the forearm's frame (X,Y,Z: the controller's
# control.force_law.push_axis; default 1,0,0, the generated patch's).
# skin-reset: the skin board is killed 1 s into the law and started again (it takes its taxel
# baselines anew, under the press); control must stay normal. Writes $SKINWBC_RESULTS/NAME-hil-*.json (NAME
# the file's) if set and every check passed (not for the fault run).
source "$(dirname "$0")/scenario-common.sh"
: "${SKINWBC_BIN:?}"
mode=${1:?MODE: skin or no_skin} seconds=${2:-5} law=${3:-feedforward} fault=${4:-none} push=${5:-1,0,0}
case $fault in none | skin-reset) ;; *) echo "FAIL scenario-forearm-force.sh: FAULT is none or skin-reset, not '$fault'"; exit 1 ;; esac
run=${SKINWBC_HIL_RUN:?the hil run of forearm-force.yaml}
direct_run=$mode extra=()
[ "$law" = feedforward ] && direct_run=feedforward_$mode
[ "$law" = parallel-normal ] && law=parallel extra=(--fixed-direction)  # control.force_law.direction: normal
S=$SKINWBC_BIN/host/sim/skinwbc-scenario
SCN=${SKINWBC_SCENARIO:-forearm-force}  # the scenario file
if rescoring; then
  restarted
  reset_done=$(cat "$L/reset-done" 2>/dev/null) || reset_done=
else
  started "force law" "$seconds"
  reset_at=$(awk -v c="$cycle" 'BEGIN { printf "%.3f", c * 1e-3 + 1 }') reset_done=
  each_turn() {  # the fault: the skin board killed 1 s into the law and started again
    if [ "$fault" = skin-reset ] && [ -z "$reset_done" ] && awk -v t="${last:-0}" -v e="$reset_at" 'BEGIN { exit !(t >= e) }'; then
      kill -9 "$(cat "$L/skin.pid")"
      "$SKINWBC_BIN/boards/posix/skinwbc-skin-board" --address 2 --serial 100 --triangles 0x007F --sensors /skinwbc-sensors --lock-step > "$L/skin2.log" 2>&1 &
      reset_done=$last
      echo "$reset_done" > "$L/reset-done"
      echo "fault: the skin board killed and started again at simulated ${last} s"
    fi
  }
  simulate_until "$end"
  [ "$fault" = skin-reset ] && wait_for 5 grep -q 'skin board' "$L/skin2.log"
fi
grep -E 'controller: (state|force law)' "$L/controller.log"
tail -n 2 "$L/motor.log"
# The truth up to the end only (the run goes on while this is scored).
awk -F, -v e="$end" 'NR == 1 || $1 <= e' "$L/truth.csv" > "$L/truth-scored.csv"
mkdir -p "$L/results" "$L/direct"
"$S" score-forearm-force "${extra[@]}" --law "$law" --push-axis "$push" --score "$mode=$L/truth-scored.csv@$cycle" --out "$L/results" > "$L/hil.txt"
cat "$L/hil.txt"
hj=$L/results/forearm-force-hil.json
{ printf '{"%s": ' "$run"; metric_object "$hj" "$mode"; printf '}\n'; } > "$L/hil-metrics.json"
score_file "$L/hil-metrics.json"
hf=$(json_num "$L/hil-metrics.json" force_error_N)
hp=$(json_num "$L/hil-metrics.json" position_error_cm)
df=- dp=-  # direct mode over the same time, beside (not asserted; not rerun when rescoring)
if ! rescoring; then
  "$S" "$SCN" "${extra[@]}" --duration "$seconds" --only "$direct_run" --out "$L/direct" > "$L/direct.txt"
  dj=$L/direct/$("$S" "$SCN" --get results).json
  df=$(metric "$dj" "$direct_run" force_error_N)
  dp=$(metric "$dj" "$direct_run" position_error_cm)
fi
echo "forearm-force $run ($mode, $law) over ${seconds} s: hil force error ${hf} N, position error ${hp} cm; direct ${df} N, ${dp} cm"
check_hil "$run" "$L/hil-metrics.json"
if [ "$fault" = skin-reset ]; then
  check "the skin board was reset mid-run (at simulated ${reset_done:-?} s)" test -n "$reset_done"
  check "the new skin board runs" grep -q 'skin board' "$L/skin2.log"
  check "control stayed normal through the reset (the skin is not a stale-checked input)" not grep -q 'state SAFE' "$L/controller.log"
  finish
fi
results=${SKINWBC_RESULTS:-}
if [ -n "$results" ] && [ "$fail" -eq 0 ] && ! rescoring; then
  mkdir -p "$results"
  name=$("$S" "$SCN" --get name)  # forearm-force, icub-forearm-force
  tag=$mode
  [ "$law" = parallel ] && tag=parallel-$mode
  provenance "$hj" "$results/$name-hil-$tag.json"
  cp "$L/truth.csv" "$results/$name-hil-$tag-truth.csv"
  echo "wrote $results/$name-hil-$tag.json"
  # The feedforward pair done (the skin run comes first, ctest order): NAME-hil.json, shaped as
  # direct mode's forearm-force.json, and the skin's value over vcan too.
  if [ "$law" = feedforward ] && [ "$mode" = no_skin ] && [ -f "$results/$name-hil-skin.json" ]; then
    fs=$(json_num "$results/$name-hil-skin.json" force_error_N)
    check "over vcan too, the skin lowers the force error ($fs N with it, $hf N without)" lt "$fs" "$hf"
    { printf '{"law": "%s", "skin": ' "$law"; metric_object "$results/$name-hil-skin.json" skin
      printf ', "no_skin": '; metric_object "$hj" no_skin; printf '}\n'; } > "$L/pair.json"
    provenance "$L/pair.json" "$results/$name-hil.json"
    echo "wrote $results/$name-hil.json"
  fi
fi
finish
