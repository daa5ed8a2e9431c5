# Shared by the scenario scripts on the bench (scenario-forearm-force.sh, scenario-wall-push.sh,
# scenario-switch-support.sh, scenario-balance.sh): the shell tests' library, the processes' liveness, the start of
# control and the simulated time. Needs SKINWBC_BENCH_LOGS; the controller's and the simulator's
# logs are controller.log and motor.log. When rescoring a kept run (lib.sh), L is that run.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
L=${SKINWBC_RESCORE:-${SKINWBC_BENCH_LOGS:?}}
alive() {
  local n
  for n in controller motor; do
    kill -0 "$(cat "$L/$n.pid")" 2>/dev/null || { echo "FAIL $n exited: $(tail -n 2 "$L/$n.log")"; exit 1; }
  done
}
# started WHAT SECONDS: waits (up to 60 s) for "controller: WHAT started at cycle N"; sets cycle,
# and end, the simulated time SECONDS later (lock step: the plant's time is the SYNC count).
started() {
  local i
  for i in $(seq 120); do grep -q "$1 started" "$L/controller.log" && break; alive; sleep 0.5; done
  grep -q "$1 started" "$L/controller.log" || { echo "FAIL the controller's $1 never started: $(tail -n 3 "$L/controller.log")"; exit 1; }
  cycle=$(grep -o "$1 started at cycle [0-9]*" "$L/controller.log" | head -n 1 | awk '{print $NF}')
  need_int "the cycle the $1 started" "$cycle"
  end=$(awk -v c="$cycle" -v s="$2" 'BEGIN { printf "%.3f", c * 1e-3 + s }')
  echo "$cycle $end" > "$L/started"  # for rescoring
}
# simulate_until END: until the truth CSV reaches END s (up to 10 min), with progress every 10 s;
# calls each_turn (if defined) with $last, the simulated time, each half second.
simulate_until() {
  local i
  last=0
  for i in $(seq 1200); do
    last=$(tail -n 1 "$L/truth.csv" 2>/dev/null | cut -d, -f1) || last=0
    declare -F each_turn > /dev/null && each_turn
    awk -v t="${last:-0}" -v e="$1" 'BEGIN { exit !(t >= e) }' && break
    alive
    [ $((i % 20)) -eq 0 ] && echo "progress: simulated ${last:-0} of $1 s; $(tail -n 1 "$L/motor.log")"
    sleep 0.5
  done
  awk -v t="${last:-0}" -v e="$1" 'BEGIN { exit !(t >= e) }' || { echo "FAIL the run reached simulated ${last:-0} of $1 s"; exit 1; }
}
# script_to_stop SECONDS: the controller's script run for SECONDS of simulated time, then the
# controller stopped (its last words: the QP's fallbacks); when rescoring, the kept run's start.
script_to_stop() {
  if rescoring; then
    restarted
    return
  fi
  started script "$1"
  simulate_until "$end"
  kill -TERM "$(cat "$L/controller.pid")"
  wait_for 10 grep -q 'QP fallbacks' "$L/controller.log"
}
# qp_fallbacks: the stopped controller's QP fallbacks to the equality law (infeasible and too large).
qp_fallbacks() {
  local infeasible too_large
  infeasible=$(field "the controller's QP fallbacks" '.*QP fallbacks to the equality law: \([0-9]*\) infeasible.*' "$L/controller.log")
  too_large=$(field "the controller's QP fallbacks (too large)" '.*QP fallbacks .* \([0-9]*\) too large.*' "$L/controller.log")
  echo $((infeasible + too_large))
}
# The start of control of a kept run.
restarted() {
  read -r cycle end < "$L/started"
  need_int "the kept run's start" "$cycle"
}
# base_drop_mm TRUTH: how far the base's height moved at most (mm), column 6 of the truth.
base_drop_mm() { awk -F, 'NR == 2 { z0 = $6 } NR > 1 { d = $6 - z0; if (d < 0) d = -d; if (d > m) m = d } END { printf "%.3f", 1000 * m }' "$1"; }
# score_floating WHAT: a floating scenario's run scored (wall-push, switch-support): control stayed
# normal, the truth cut at $end, scored from $cycle by skinwbc-scenario score-WHAT ($S); sets hj to
# its JSON.
score_floating() {
  check "control stayed normal" not grep -q 'state SAFE' "$L/controller.log"
  awk -F, -v e="$end" 'NR == 1 || $1 <= e' "$L/truth.csv" > "$L/truth-scored.csv"
  mkdir -p "$L/results" "$L/direct"
  "$S" "score-$1" --truth "$L/truth-scored.csv@$cycle" --out "$L/results" > "$L/hil.txt"
  cat "$L/hil.txt"
  hj=$L/results/$1-hil.json
}
