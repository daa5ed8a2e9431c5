#!/usr/bin/env bash
# HIL scenario forearm-force (§4.3.2), parallel control: MuJoCo's robot (skinwbc-motor-sim
# --plant mujoco --scene forearm-bar) on CAN, its skin and F/T physics through the posix boards'
# own firmware, skinwbc-controller running control.force_law in lock step. Scored from the
# simulator's truth CSV as direct mode scores itself (skinwbc-scenario score-forearm-force), then
# compared with direct mode over the same time.
# Usage (inside the bench): scenario-forearm-force.sh RUN SECONDS, RUN = skin or no_skin (the
# controller's config must match). Writes $SKINWBC_RESULTS/forearm-force-hil-RUN.json if set.
set -uo pipefail
: "${SKINWBC_BENCH_LOGS:?}" "${SKINWBC_BIN:?}"
run=${1:?RUN: skin or no_skin} seconds=${2:-5}
L=$SKINWBC_BENCH_LOGS
S=$SKINWBC_BIN/host/sim/skinwbc-scenario
fail=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }
for _ in $(seq 120); do grep -q 'force law started' "$L/controller.log" && break; sleep 0.5; done
check "the controller's force law took over (F/T tared)" "grep -q 'force law started' '$L/controller.log'"
cycle=$(grep -o 'force law started at cycle [0-9]*' "$L/controller.log" | head -n 1 | awk '{print $NF}')
[ -n "$cycle" ] || { tail -n 5 "$L/controller.log"; exit 1; }
# Until the truth covers SECONDS of the law (lock step: the plant's time is the controller's).
end=$(awk -v c="$cycle" -v s="$seconds" 'BEGIN { printf "%.3f", c * 1e-3 + s }')
last=0
for i in $(seq 900); do
  last=$(tail -n 1 "$L/truth.csv" 2>/dev/null | cut -d, -f1)
  awk -v t="${last:-0}" -v e="$end" 'BEGIN { exit !(t >= e) }' && break
  [ $((i % 20)) -eq 0 ] && echo "progress: simulated ${last:-0} of $end s; $(tail -n 1 "$L/motor.log")"
  sleep 0.5
done
check "the run covered ${seconds} s of the law (simulated up to ${last} s)" "awk -v t='${last:-0}' -v e='$end' 'BEGIN { exit !(t >= e) }'"
grep -E 'controller: (state|force law)' "$L/controller.log"
tail -n 2 "$L/motor.log"
mkdir -p "$L/results"
# The truth up to the end only (the run goes on while this is scored).
awk -F, -v e="$end" 'NR == 1 || $1 <= e' "$L/truth.csv" > "$L/truth-scored.csv"
"$S" score-forearm-force --score "$run=$L/truth-scored.csv@$cycle" --out "$L/results" | tee "$L/hil.txt"
"$S" forearm-force --duration "$seconds" --only "$run" | tee "$L/direct.txt"
read -r hf hp <<< "$(awk -v r="$run" '$1 == r { print $2, $3 }' "$L/hil.txt")"
read -r df dp <<< "$(awk -v r="$run" '$1 == r { print $2, $3 }' "$L/direct.txt")"
echo "forearm-force $run over ${seconds} s: hil force error ${hf} N, position error ${hp} cm; direct ${df} N, ${dp} cm"
# Within 2x of the thesis (parallel: 1.1 N / 1.5 cm with skin, 1.4 N / 2.3 cm without).
if [ "$run" = skin ]; then tf=1.1 tp=1.5; else tf=1.4 tp=2.3; fi
check "hil force error within 2x the thesis's ($hf <= 2 x $tf N)" "awk -v a='$hf' -v t='$tf' 'BEGIN { exit !(a <= 2 * t) }'"
check "hil position error within 2x the thesis's ($hp <= 2 x $tp cm)" "awk -v a='$hp' -v t='$tp' 'BEGIN { exit !(a <= 2 * t) }'"
# Agreement with direct mode: the boards' quantisation, their skin physics and the lock step's
# start differ from direct mode's, so within 0.5 N and 0.5 cm (docs/scenarios.md).
check "hil agrees with direct mode (force within 0.5 N)" "awk -v a='$hf' -v b='$df' 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 0.5) }'"
check "hil agrees with direct mode (position within 0.5 cm)" "awk -v a='$hp' -v b='$dp' 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 0.5) }'"
if [ -n "${SKINWBC_RESULTS:-}" ]; then
  mkdir -p "$SKINWBC_RESULTS" && cp "$L/results/forearm-force-hil.json" "$SKINWBC_RESULTS/forearm-force-hil-$run.json" &&
    cp "$L/truth-scored.csv" "$SKINWBC_RESULTS/forearm-force-hil-$run-truth.csv" && echo "wrote $SKINWBC_RESULTS/forearm-force-hil-$run.json"
fi
exit $fail
