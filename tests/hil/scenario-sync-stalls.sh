#!/usr/bin/env bash
# HIL: the lock step's pairing through board stalls in a controller run (ctest hil_controller_sync_stalls).
# The bench of hil_sim_forearm_press: MuJoCo's robot (skinwbc-motor-sim, scene forearm-press), the
# posix skin and F/T boards on its sensor channel, the controller (controller-full.yaml) the SYNC
# master. At chosen cycles the skin board is stopped (SIGSTOP) for 2 s, then the F/T board for
# 1.5 s, as a UML stall would: the controller goes on without them, and their backlogs, more SYNCs
# than a stamp tells apart, come late. Every sample must still be filed under the SYNC it answers:
# the SYNC cycles each board answered in SKINWBC_SYNC_DIGEST's window (count and sum) equal those
# the controller filed its samples under, and the stalled boards' samples were counted late.
source "$(dirname "$0")/lib.sh"
: "${SKINWBC_BENCH_LOGS:?}" "${SKINWBC_SYNC_DIGEST:?the window the digests cover, FROM:TO}"
L=$SKINWBC_BENCH_LOGS
to=${SKINWBC_SYNC_DIGEST#*:}
need_int "the digest window's end" "$to"
cycles() { sed -n 's/.* cycles=\([0-9]*\).*/\1/p' "$L/controller.log" | tail -n 1; }
at_cycle() { local c; c=$(cycles); [ -n "$c" ] && [ "$c" -ge "$1" ]; }
check "the controller reached normal control" wait_for 60 grep -q 'state normal' "$L/controller.log"
stall() {  # BOARD SECONDS AT_CYCLE
  wait_for 120 at_cycle "$3" || { echo "FAIL the controller did not reach cycle $3 (at $(cycles))"; exit 1; }
  kill -STOP "$(cat "$L/$1.pid")"
  sleep "$2"
  kill -CONT "$(cat "$L/$1.pid")"
  echo "the $1 board stopped for $2 s at cycle $(cycles)"
}
stall skin 2 300
stall ft 1.5 $((300 + (to - 300) / 2))
check "the run went past the window's end ($to)" wait_for 120 at_cycle $((to + 100))
# The master first: no SYNC after it, and every answer in the window has come.
kill -TERM "$(cat "$L/controller.pid")"
check "the controller stopped" wait_for 10 grep -q 'controller: lock step' "$L/controller.log"
grep -E 'controller: (lock step|sync digest)' "$L/controller.log"
for b in skin ft; do
  kill -TERM "$(cat "$L/$b.pid")"
  wait_for 10 grep -q "$b board: sync digest" "$L/$b.log"
  bn=$(field "$b board digest count" ".*$b board: sync digest .*: \([0-9]*\) samples.*" "$L/$b.log")
  bs=$(field "$b board digest sum" ".*$b board: sync digest .*, sum \([0-9]*\).*" "$L/$b.log")
  cn=$(field "controller's $b digest count" ".*sync digest $b .*: \([0-9]*\) samples.*" "$L/controller.log")
  cs=$(field "controller's $b digest sum" ".*sync digest $b .*, sum \([0-9]*\) .*" "$L/controller.log")
  late=$(field "controller's $b late samples" ".*sync digest $b .*(\([0-9]*\) late).*" "$L/controller.log")
  check "every $b sample filed under its own SYNC (board: $bn samples, sum $bs; controller: $cn, $cs)" same "$bn $bs" "$cn $cs"
  check "the $b board's stall made its samples late ($late)" lt 0 "$late"
  check "the $b digest covers samples ($bn)" lt 0 "$bn"
done
finish
