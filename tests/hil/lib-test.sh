#!/usr/bin/env bash
# lib.sh's own behaviour (ctest hil_lib_wait_for): the command wait_for waits on sees the caller's
# variables, however they are named (scenario-busload.sh's n once read wait_for's counter), and
# wait_for retries until the command succeeds, or is false.
source "$(dirname "$0")/lib.sh"
n=500 i=7
seen=
probe() { seen="$n $i"; }
wait_for 1 probe
check "the command waited on sees the caller's n and i ($seen)" same "$seen" "500 7"
tries=0
third() { tries=$((tries + 1)); [ "$tries" -ge 3 ]; }
check "wait_for retries until the command succeeds" wait_for 2 third
check "and stops there (tries: $tries)" eq "$tries" 3
check "a command that never succeeds leaves wait_for false" not wait_for 1 false
finish
