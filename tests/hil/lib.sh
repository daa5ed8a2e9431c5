# The shell tests' library: every script under tests/hil and tests/results sources it.
# Strict mode; checks that fail on an empty or non-numeric figure; a scorer whose exit status counts.
#   source "$(dirname "$0")/lib.sh"
#   check "what" le "$x" 3.4        # a failed check is counted, the script goes on, finish exits 1
#   x=$(json_num FILE key)           # the script stops (exit 1) when the key is missing or not a number
#   finish
set -euo pipefail
fail=0
script_command="$(basename "$0")${*:+ $*}"  # the sourcing script's command line, for provenance
# Rescoring (below) works on a copy of the kept run: the kept run is never changed, so the
# self-tests that rescore it may run side by side, and its hil-metrics.json stay as measured.
if [ -n "${SKINWBC_RESCORE:-}" ]; then
  [ -d "$SKINWBC_RESCORE" ] || { echo "FAIL SKINWBC_RESCORE: no kept run at $SKINWBC_RESCORE" >&2; exit 1; }
  rescore_copy=$(mktemp -d "${TMPDIR:-/tmp}/skinwbc-rescore.XXXXXX")
  trap 'rm -rf "$rescore_copy"' EXIT
  cp -r "$SKINWBC_RESCORE/." "$rescore_copy"
  SKINWBC_RESCORE=$rescore_copy
fi

# need_num NAME VALUE: VALUE is a number, or the test fails here, naming NAME.
need_num() {
  [[ ${2-} =~ ^[-+]?([0-9]+([.][0-9]*)?|[.][0-9]+)([eE][-+]?[0-9]+)?$ ]] && return 0
  echo "FAIL $1: not a number: '${2-}'" >&2
  exit 1
}
# need_int NAME VALUE: a whole number (a count).
need_int() {
  [[ ${2-} =~ ^[0-9]+$ ]] && return 0
  echo "FAIL $1: not a count: '${2-}'" >&2
  exit 1
}

# check WHAT CMD ARGS...: runs CMD (no eval); a false result is counted, and the script goes on.
check() {
  local what=$1
  shift
  if "$@"; then echo "ok   $what"; else echo "FAIL $what"; fail=1; fi
}
# Comparisons for check: each argument must be a number (an empty one ends the test).
le() { need_num "le $1" "$1"; need_num "le $2" "$2"; awk -v a="$1" -v b="$2" 'BEGIN { exit !(a <= b) }'; }
lt() { need_num "lt $1" "$1"; need_num "lt $2" "$2"; awk -v a="$1" -v b="$2" 'BEGIN { exit !(a < b) }'; }
ge() { le "$2" "$1"; }
not() { ! "$@"; }
# same A B: the same text, and not empty (counts and sums compared whole).
same() { [ -n "$1" ] && [ "$1" = "$2" ]; }
eq() { need_num "eq $1" "$1"; need_num "eq $2" "$2"; awk -v a="$1" -v b="$2" 'BEGIN { exit !(a == b) }'; }
# within A B TOL: |A - B| <= TOL.
within() {
  need_num "within $1" "$1"; need_num "within $2" "$2"; need_num "within $3" "$3"
  awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'
}

# json_num FILE KEY: the first number under "KEY" in a JSON file; the test stops when there is none.
json_num() {
  local v
  v=$(grep -o "\"$2\": *[-0-9.eE+]*" "$1" | head -n 1 | sed 's/.*: *//') || v=
  need_num "$1: $2" "$v"
  echo "$v"
}
# metric JSON RUN METRIC: a value from skinwbc-scenario's RESULTS.json ({"RUN": {"METRIC": v, ...}}).
metric() {
  local v
  v=$(sed -n "s/.*\"$2\": {\([^}]*\)}.*/\1/p" "$1" | grep -o "\"$3\": [^,}]*" | awk '{ print $2 }') || v=
  need_num "$1: $2.$3" "$v"
  echo "$v"
}
# metric_object JSON KEY: the object {...} under "KEY" (flat), which must be there.
metric_object() {
  local v
  v=$(sed -n "s/.*\"$2\": \({[^}]*}\).*/\1/p" "$1" | head -n 1) || v=
  [ -n "$v" ] || { echo "FAIL $1: no object $2" >&2; exit 1; }
  printf '%s' "$v"
}
# field WHAT REGEX FILE: the first capture (\1) of a sed regex over FILE, which must be a number.
field() {
  local v
  v=$(sed -n "s/$2/\1/p" "$3" | head -n 1) || v=
  need_num "$1" "$v"
  echo "$v"
}

# The self-test of the checks (ctest hil_checks_fail_on_*): SKINWBC_BREAK_SCORER breaks what the
# scorers hand the checks, on purpose: "empty" hands nothing, "past" every figure 1000 times larger.
# A script's checks must then fail. Scorers hand their figures through score (stdout) or score_file.
break_figures() {
  case "${SKINWBC_BREAK_SCORER:-}" in
    "") cat ;;
    empty) cat > /dev/null ;;
    past) perl -pe 's/(?<![\w.])(-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?)/$1 * 1000/ge' ;;
    *) echo "FAIL SKINWBC_BREAK_SCORER: '$SKINWBC_BREAK_SCORER' (empty or past)" >&2; exit 2 ;;
  esac
}
# score CMD ARGS...: runs a scorer and prints its figures; a scorer that fails ends the test.
score() {
  local out
  out=$("$@") || { echo "FAIL the scorer failed: $*" >&2; exit 1; }
  printf '%s\n' "$out" | break_figures
}
# score_file FILE: a scorer's results file, as the checks will read it.
score_file() {
  local t
  t=$(break_figures < "$1")
  printf '%s' "$t" > "$1"
  [ -z "$t" ] || echo >> "$1"
}
# check_hil RUN FILE: the scenario file's hil metrics of RUN against FILE ({RUN: {METRIC: v}}),
# with their thesis figures, baselines and bounds (skinwbc-scenario --check-hil); counted as a check.
check_hil() {
  "$SKINWBC_BIN/host/sim/skinwbc-scenario" "$SCN" --check-hil "$1" --results "$2" && echo "ok   the hil metrics of run $1" ||
    { echo "FAIL the hil metrics of run $1"; fail=1; }
}

# Rescoring a kept run (the self-test of the checks runs a script's scoring on a run kept by
# SKINWBC_KEEP_RUN, without the bench): rescoring is true then, and L is that run's directory.
rescoring() { [ -n "${SKINWBC_RESCORE:-}" ]; }
# keep_run: the run's directory, scored, is copied to SKINWBC_KEEP_RUN (if set) for rescoring and
# for the baselines (its hil-metrics.json); finish calls it.
keep_run() {
  if [ -n "${SKINWBC_KEEP_RUN:-}" ] && ! rescoring; then
    rm -rf "$SKINWBC_KEEP_RUN"
    mkdir -p "$(dirname "$SKINWBC_KEEP_RUN")"
    cp -r "$L" "$SKINWBC_KEEP_RUN"
  fi
}

# wait_for SECONDS CMD ARGS...: until CMD succeeds (every 0.1 s), at most SECONDS; false after.
# Its counters have names no caller uses: bash scopes dynamically, so the command waited on sees
# wait_for's locals. (They were n and i: scenario-busload.sh's recorded() read n = 100 for its 500
# SYNCs, stopped candump at 300 lines, and hil_bench_bus_load failed when candump lagged.)
wait_for() {
  local _wait_for_tenths=$(($1 * 10)) _wait_for_k
  shift
  for ((_wait_for_k = 0; _wait_for_k < _wait_for_tenths; ++_wait_for_k)); do "$@" && return 0; sleep 0.1; done
  "$@"
}

# provenance SRC DST: SRC's JSON object into DST with where it came from: the commit, the date and
# the command ("provenance": {...}), for make results.
provenance() {
  local commit
  commit=$(git -C "$(dirname "${BASH_SOURCE[0]}")" rev-parse --short HEAD 2>/dev/null) || commit=unknown
  { tr -d '\n' < "$1" | sed 's/}[[:space:]]*$//'
    printf ', "provenance": {"commit": "%s", "date": "%s", "command": "%s"}}\n' "$commit" "$(date -u +%Y-%m-%dT%H:%M:%SZ)" "${script_command//\"/\'}"; } > "$2"
}

# lines_at_least N REGEX FILE: FILE has N lines or more matching REGEX (for wait_for: read anew each time).
lines_at_least() { [ "$(grep -cE "$2" "$3" 2> /dev/null)" -ge "$1" ]; }

# finish: the script's status, 1 when any check failed.
finish() {
  [ -n "${L:-}" ] && keep_run
  [ "$fail" -eq 0 ] && echo "all checks passed" || echo "some checks FAILED"
  exit "$fail"
}
