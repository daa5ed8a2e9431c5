#!/usr/bin/env bash
# HIL scenario forearm-force (§4.3.2): MuJoCo's robot (skinwbc-motor-sim --plant mujoco
# --scene forearm-rope, or forearm-bar for the parallel law) on CAN, its skin and F/T physics through the posix boards'
# own firmware, skinwbc-controller running control.force_law in lock step. Scored from the
# simulator's truth CSV as direct mode scores itself (skinwbc-scenario score-forearm-force), then
# compared with direct mode over the same time.
# Run as `skinwbc-scenario forearm-force --mode hil --run NAME` (host/sim/scenarios/forearm-force.yaml:
# the bench's processes, and the thesis's figures, bounds and tolerances this script asserts).
# Usage (inside the bench): scenario-forearm-force.sh RUN SECONDS LAW [skin-reset], RUN = skin or
# no_skin, LAW = feedforward, parallel or parallel-normal (direction: normal); the controller's
# config and the scene must match.
# skin-reset: the skin board is killed 1 s into the law and started again (it takes its taxel
# baselines anew, under the press); control must stay normal and the force error within 2x of
# the nominal run's (0.095 N, docs/results.md). Writes $SKINWBC_RESULTS/forearm-force-hil-RUN.json if set.
set -uo pipefail
: "${SKINWBC_BENCH_LOGS:?}" "${SKINWBC_BIN:?}"
run=${1:?RUN: skin or no_skin} seconds=${2:-5} law=${3:-feedforward} fault=${4:-}
direct_run=$run extra=()
[ "$law" = feedforward ] && direct_run=feedforward_$run
[ "$law" = parallel-normal ] && law=parallel extra=(--fixed-direction)  # control.force_law.direction: normal
source "$(dirname "$0")/scenario-common.sh"
S=$SKINWBC_BIN/host/sim/skinwbc-scenario
SCN=${SKINWBC_SCENARIO:-forearm-force}  # the scenario file
get() { "$S" "$SCN" --get "$1" || { echo "scenario-forearm-force.sh: $SCN has no $1" >&2; exit 2; }; }
started "force law" "$seconds"
reset_at=$(awk -v c="$cycle" 'BEGIN { printf "%.3f", c * 1e-3 + 1 }') reset_done=
each_turn() {  # the fault: the skin board killed 1 s into the law and started again
  if [ "$fault" = skin-reset ] && [ -z "$reset_done" ] && awk -v t="${last:-0}" -v e="$reset_at" 'BEGIN { exit !(t >= e) }'; then
    kill -9 "$(cat "$L/skin.pid")"
    "$SKINWBC_BIN/boards/posix/skinwbc-skin-board" --address 2 --serial 100 --triangles 0x007F --sensors /skinwbc-sensors --lock-step > "$L/skin2.log" 2>&1 &
    reset_done=$last
    echo "fault: the skin board killed and started again at simulated ${last} s"
  fi
}
simulate_until "$end"
grep -E 'controller: (state|force law)' "$L/controller.log"
tail -n 2 "$L/motor.log"
mkdir -p "$L/results"
# The skin run comes first (ctest order): it drops an earlier pair's files.
results=${SKINWBC_RESULTS:-}
[ -n "$fault" ] && results=  # a fault run's figures are not the scenario's
# The parallel law's run writes forearm-force-hil-parallel-RUN.json beside the feedforward pair.
[ "$law" = parallel ] && [ -n "$results" ] && { mkdir -p "$results"; }
[ -n "$results" ] && [ "$run" = skin ] && [ "$law" = feedforward ] && rm -f "$results"/forearm-force-hil.json "$results"/forearm-force-hil-skin.json "$results"/forearm-force-hil-no_skin.json
# The truth up to the end only (the run goes on while this is scored).
awk -F, -v e="$end" 'NR == 1 || $1 <= e' "$L/truth.csv" > "$L/truth-scored.csv"
tag=$run
[ "$law" = parallel ] && tag=parallel-$run
[ -n "$results" ] && mkdir -p "$results" && cp "$L/truth.csv" "$results/forearm-force-hil-$tag-truth.csv"
"$S" score-forearm-force "${extra[@]}" --law "$law" --score "$run=$L/truth-scored.csv@$cycle" --out "$L/results" | tee "$L/hil.txt"
mkdir -p "$L/direct"
"$S" "$SCN" "${extra[@]}" --duration "$seconds" --only "$direct_run" --out "$L/direct" | tee "$L/direct.txt"
read -r hf hp <<< "$(awk -v r="$run" '$1 == r { print $2, $3 }' "$L/hil.txt")"
dj=$L/direct/$(get results).json
df=$(metric "$dj" "$direct_run" force_error_N) dp=$(metric "$dj" "$direct_run" position_error_cm)
echo "forearm-force $run ($law) over ${seconds} s: hil force error ${hf} N, position error ${hp} cm; direct ${df} N, ${dp} cm"
# The file's bounds on direct mode's run (within 2x of the thesis), and its tolerances against
# direct mode over the same time: the boards' quantisation, their skin physics and the lock step's
# start differ from direct mode's (docs/scenarios.md).
tf=$(get "thesis.$direct_run.force_error_N") mf=$(get "max.$direct_run.force_error_N") tol_f=$(get hil.tolerance.force_error_N)
check "hil force error within the file's bound ($hf <= $mf N; thesis $tf N)" "awk -v a='$hf' -v t='$mf' 'BEGIN { exit !(a <= t) }'"
if [ "$law" = parallel ]; then
  tp=$(get "thesis.$direct_run.position_error_cm") mp=$(get "max.$direct_run.position_error_cm") tol_p=$(get hil.tolerance.parallel_position_error_cm)
  check "hil position error within the file's bound ($hp <= $mp cm; thesis $tp cm)" "awk -v a='$hp' -v t='$mp' 'BEGIN { exit !(a <= t) }'"
else
  tol_p=$(get hil.tolerance.position_error_cm)
fi
check "hil agrees with direct mode (force within $tol_f N)" "awk -v a='$hf' -v b='$df' -v t='$tol_f' 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'"
check "hil agrees with direct mode (position within $tol_p cm)" "awk -v a='$hp' -v b='$dp' -v t='$tol_p' 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'"
if [ "$fault" = skin-reset ]; then
  check "the skin board was reset mid-run" "[ -n '$reset_done' ]"
  sleep 1
  check "the new skin board runs (its log: $(tail -n 1 "$L/skin2.log" | cut -c1-80))" "grep -q 'skin board' '$L/skin2.log'"
  check "control stayed normal through the reset (the skin is not a stale-checked input)" "! grep -q 'state SAFE' '$L/controller.log'"
  tr=$(get hil.tolerance.skin_reset_force_error_N)
  check "the force error stays within 2x of the nominal run's ($hf <= $tr N)" "awk -v a='$hf' -v t='$tr' 'BEGIN { exit !(a <= t) }'"
  exit $fail
fi
if [ -n "$results" ] && [ "$law" = parallel ]; then
  cp "$L/results/forearm-force-hil.json" "$results/forearm-force-hil-$tag.json" && echo "wrote $results/forearm-force-hil-$tag.json"
elif [ -n "$results" ]; then
  R=$results
  mkdir -p "$R" && cp "$L/results/forearm-force-hil.json" "$R/forearm-force-hil-$run.json" && echo "wrote $R/forearm-force-hil-$run.json"
  # Both runs done: forearm-force-hil.json, shaped as direct mode's forearm-force.json.
  if [ -f "$R/forearm-force-hil-skin.json" ] && [ -f "$R/forearm-force-hil-no_skin.json" ]; then
    fs=$(json_num "$R/forearm-force-hil-skin.json" force_error_N) fn=$(json_num "$R/forearm-force-hil-no_skin.json" force_error_N)
    check "over vcan too, the skin lowers the force error ($fs N with it, $fn N without)" "awk -v a='$fs' -v b='$fn' 'BEGIN { exit !(a < b) }'"
    { printf '{"law": "%s", ' "$law"; sed 's/^{//; s/}$//' "$R/forearm-force-hil-skin.json" | tr -d '\n'; printf ', ';
      sed 's/^{//' "$R/forearm-force-hil-no_skin.json"; } > "$R/forearm-force-hil.json" && echo "wrote $R/forearm-force-hil.json"
  fi
fi
exit $fail
