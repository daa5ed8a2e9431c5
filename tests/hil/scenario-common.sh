# Shared by the scenario scripts, inside the bench (scenario-forearm-force.sh, scenario-wall-push.sh):
# checks, the processes' liveness, the start of control and the simulated time. Needs
# SKINWBC_BENCH_LOGS; the controller's and the simulator's logs are controller.log and motor.log.
L=$SKINWBC_BENCH_LOGS
fail=0
# metric JSON RUN METRIC: a value from skinwbc-scenario's RESULTS.json ({"RUN": {"METRIC": v, ...}, ...}).
metric() { sed -n "s/.*\"$2\": {\([^}]*\)}.*/\1/p" "$1" | grep -o "\"$3\": [^,}]*" | awk '{ print $2 }'; }
# json_num JSON KEY: the first number under "KEY" anywhere in a JSON file (a flat result).
json_num() { grep -o "\"$2\": [-0-9.e+]*" "$1" | head -n 1 | awk '{ print $2 }'; }
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }
alive() { for n in controller motor; do kill -0 "$(cat "$L/$n.pid")" 2>/dev/null || { echo "FAIL $n exited: $(tail -n 2 "$L/$n.log")"; exit 1; }; done; }
# started WHAT SECONDS: waits (up to 60 s) for "controller: WHAT started at cycle N"; sets cycle,
# and end, the simulated time SECONDS later (lock step: the plant's time is the SYNC count).
started() {
  for _ in $(seq 120); do grep -q "$1 started" "$L/controller.log" && break; alive; sleep 0.5; done
  check "the controller's $1 started" "grep -q '$1 started' '$L/controller.log'"
  cycle=$(grep -o "$1 started at cycle [0-9]*" "$L/controller.log" | head -n 1 | awk '{print $NF}')
  [ -n "$cycle" ] || { tail -n 5 "$L/controller.log"; exit 1; }
  end=$(awk -v c="$cycle" -v s="$2" 'BEGIN { printf "%.3f", c * 1e-3 + s }')
}
# simulate_until END: until the truth CSV reaches END s (up to 10 min), with progress every 10 s;
# calls each_turn (if defined) with $last, the simulated time, each half second.
simulate_until() {
  last=0
  for i in $(seq 1200); do
    last=$(tail -n 1 "$L/truth.csv" 2>/dev/null | cut -d, -f1)
    declare -F each_turn > /dev/null && each_turn
    awk -v t="${last:-0}" -v e="$1" 'BEGIN { exit !(t >= e) }' && break
    alive
    [ $((i % 20)) -eq 0 ] && echo "progress: simulated ${last:-0} of $1 s; $(tail -n 1 "$L/motor.log")"
    sleep 0.5
  done
  check "the run covered up to $1 s (simulated up to ${last} s)" "awk -v t='${last:-0}' -v e='$1' 'BEGIN { exit !(t >= e) }'"
}
