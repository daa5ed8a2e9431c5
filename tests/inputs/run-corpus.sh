#!/usr/bin/env bash
# run-corpus.sh CASES: every bad (and awkward but good) input of the corpus through its tool, under
# a time limit and an address-space limit. Each line of CASES is
#   EXPECT | INPUT | COMMAND
# EXPECT: error (a non-zero exit below 124, with a message naming INPUT's file), ok (exit 0), or
# either with ~TEXT (the tool's output must contain TEXT). INPUT is relative to CASES' directory;
# INPUT "-" is none (an option's value is the bad input). In COMMAND, @ is INPUT's path, $DIR
# CASES' directory and $OUT a scratch directory. Tools are found on PATH.
# Never passes a signal, a timeout, or an error that does not name the file.
set -euo pipefail
cases=${1:?usage: run-corpus.sh CASES}
dir=$(cd "$(dirname "$cases")" && pwd)
seconds=${CORPUS_SECONDS:-30}
vmem_kb=${CORPUS_VMEM_KB:-4194304}  # 4 GiB: a tool that tries to allocate more is a failure
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
n=0 bad=0
while IFS= read -r line || [ -n "$line" ]; do
  case "$line" in '' | '#'*) continue ;; esac
  IFS='|' read -r expect input cmd <<< "$line"
  trim() { local s=${1#"${1%%[![:space:]]*}"}; printf '%s' "${s%"${s##*[![:space:]]}"}"; }
  expect=$(trim "$expect") input=$(trim "$input") cmd=$(trim "$cmd")
  want=${expect%%~*} text=""
  [[ $expect == *~* ]] && text=${expect#*~}
  path=$dir/$input
  [ "$input" = - ] && path=-
  if [ "$path" != - ] && [ ! -e "$path" ]; then
    echo "FAIL $input: no such input"
    bad=$((bad + 1)) n=$((n + 1))
    continue
  fi
  out=$scratch/case$n
  mkdir -p "$out"
  run=${cmd//@/$path}
  run=${run//\$OUT/$out}
  run=${run//\$DIR/$dir}
  rc=0
  (ulimit -v "$vmem_kb"; exec timeout -k 5 "$seconds" bash -c "$run") > "$out/log" 2>&1 < /dev/null || rc=$?
  n=$((n + 1))
  why=""
  if [ "$rc" -ge 124 ]; then
    why="exit $rc (124: timeout, above 128: a signal)"
  elif [ "$want" = ok ] && [ "$rc" -ne 0 ]; then
    why="exit $rc, expected 0"
  elif [ "$want" = error ] && [ "$rc" -eq 0 ]; then
    why="exit 0, expected an error"
  elif [ "$want" = error ] && [ "$path" != - ] && ! grep -aqF "$(basename "$input")" "$out/log"; then
    why="the message does not name $(basename "$input")"
  elif [ -n "$text" ] && ! grep -aqF -- "$text" "$out/log"; then
    why="no '$text' in the output"
  elif [ "$want" != ok ] && [ "$want" != error ]; then
    why="EXPECT '$expect' is not error or ok"
  fi
  if [ -n "$why" ]; then
    echo "FAIL $input: $why; $cmd"
    sed 's/^/     | /' "$out/log" | head -n 8
    bad=$((bad + 1))
  else
    echo "ok   $input ($want, exit $rc): $(grep -av '^reading\|^  dataset\|^simulating' "$out/log" | head -n 1 | cut -c1-150)"
  fi
done < "$cases"
echo "$n inputs, $bad failed"
[ "$n" -ge 1 ] && [ "$bad" -eq 0 ]
