#!/usr/bin/env bash
# HIL scenario calibrate-skin (§2.3, Table 2.1): skinwbc-poke-sim holds the arm in the 7 poses and
# pokes the forearm, as the lock step's clock; the physics go through the posix skin and F/T
# boards' own firmware (baselines and compensation, 6x6 calibration) onto vcan0, where
# skinwbc-skin-record records the dataset; skinwbc-calibrate then calibrates it. The same pokes go
# through direct mode's sensor model (poke-sim --direct) and are calibrated too.
# Both boards are stopped (SIGSTOP) for 1.5 s while poking, the F/T board then the skin board, as a
# UML stall would: poke-sim waits for them, and every sample is still filed under the SYNC it
# answers (the boards' and the recorder's sync digests agree, SKINWBC_SYNC_DIGEST).
# Run as `skinwbc-scenario calibrate-skin --mode hil` (host/sim/scenarios/calibrate-skin.yaml: the
# boards, and the hil metrics with their bounds from our baselines).
# Usage (inside the bench, the skin board 2 and the F/T board 5 started in lock step on the sensor
# channel): scenario-calibrate-skin.sh [POKES_PER_MINUTE]. Writes $SKINWBC_RESULTS/calibrate-skin-hil.json if set.
source "$(dirname "$0")/lib.sh"
: "${SKINWBC_BIN:?}"
L=${SKINWBC_RESCORE:-${SKINWBC_BENCH_LOGS:?}}
ppm=${1:-20} run=${SKINWBC_HIL_RUN:-hil_rate}
B=$SKINWBC_BIN/host
SCN=${SKINWBC_SCENARIO:-calibrate-skin}  # the scenario file
tu=$("$B/sim/skinwbc-scenario" "$SCN" --get thesis.hil_rate.mean_error_mm_unconstrained)
tm=$("$B/sim/skinwbc-scenario" "$SCN" --get thesis.hil_rate.mean_error_mm_mesh)
if ! rescoring; then
  "$B/apps/skin_record/skinwbc-skin-record" --can vcan0 -o "$L/pokes-hil.txt" --json "$L/record.json" --idle-s 3 \
    --full-scale 100 100 100 10 10 10 > "$L/record.log" 2>&1 &
  rec=$!
  wait_for 5 grep -q recording "$L/record.log"
  # The stalls, at chosen moments: 5 s into the pokes the F/T board, 10 s in the skin board.
  stall() {  # BOARD: SIGSTOP for 1.5 s
    kill -STOP "$(cat "$L/$1.pid")"
    sleep 1.5
    kill -CONT "$(cat "$L/$1.pid")"
    echo "scenario-calibrate-skin.sh: the $1 board stopped for 1.5 s"
  }
  ( wait_for 60 grep -q poking "$L/poke.log" && sleep 5 && stall ft && sleep 3.5 && stall skin ) &
  stalls=$!
  "$B/apps/poke_sim/skinwbc-poke-sim" --can vcan0 --pokes-per-minute "$ppm" --ft-full-scale 100 100 100 10 10 10 --direct "$L/pokes-direct.txt" \
    --reference "$L/true.taxels" --mesh "$L/mesh.txt" --json "$L/poke.json" > "$L/poke.log" 2>&1 || { tail -n 20 "$L/poke.log"; echo "FAIL poke-sim"; exit 1; }
  tail -n 1 "$L/poke.log"
  check "both boards were stopped for 1.5 s while poking" wait "$stalls"
  check "the recorder stopped by itself" wait "$rec"
  tail -n 2 "$L/record.log"
  # The boards stop now, and print the SYNCs they answered.
  for b in skin ft; do kill -TERM "$(cat "$L/$b.pid")"; done
  check "the boards stopped" wait_for 10 grep -q 'ft board: sync digest' "$L/ft.log"
  wait_for 10 grep -q 'skin board: sync digest' "$L/skin.log"
  played=$(json_num "$L/poke.json" events)
  late=$(json_num "$L/poke.json" late)
  unanswered=$(json_num "$L/poke.json" unanswered)
  events=$(json_num "$L/record.json" events)
  check "poke-sim waited out both stalls: no answer late, none unanswered while poking ($late, $unanswered)" eq $((late + unanswered)) 0
  for k in unpaired_after_first skin_lost ft_lost syncs_lost; do
    v=$(json_num "$L/record.json" $k)
    check "the recording: $k 0 ($v)" eq "$v" 0
  done
  # Every played event is one skin sample, plus the warm-up's and the tail's rest samples.
  check "an event recorded for each played ($events recorded, $played played)" within "$events" $((played + 5)) 5
  # The oracle: the SYNCs each board answered against those the recorder filed its samples under.
  for b in skin ft; do
    bn=$(field "$b board digest count" ".*$b board: sync digest .*: \([0-9]*\) samples.*" "$L/$b.log")
    bs=$(field "$b board digest sum" ".*$b board: sync digest .*, sum \([0-9]*\).*" "$L/$b.log")
    rn=$(json_num "$L/record.json" ${b}_digest_count)
    rs=$(json_num "$L/record.json" ${b}_digest_sum)
    check "every $b sample filed under its own SYNC (board: $bn samples, sum $bs; recorder: $rn, $rs)" same "$bn $bs" "$rn $rs"
    check "the $b digest covers samples ($bn)" lt 0 "$bn"
  done
fi
C=$B/estimation/apps/skinwbc-calibrate
"$C" "$L/pokes-hil.txt" --mesh "$L/mesh.txt" -o "$L/taxels-hil.txt" --reference "$L/true.taxels" --json "$L/hil.json" > "$L/hil.txt"
"$C" "$L/pokes-direct.txt" --mesh "$L/mesh.txt" -o "$L/taxels-direct.txt" --reference "$L/true.taxels" --json "$L/direct.json" > "$L/direct.txt"
{ printf '{"%s": {' "$run"; grep -o '"mean_error_mm_[a-z]*": [-0-9.eE+]*' "$L/hil.json" | head -n 2 | paste -sd, | tr -d '\n'; printf '}}\n'; } > "$L/hil-metrics.json"
score_file "$L/hil-metrics.json"
hu=$(json_num "$L/hil-metrics.json" mean_error_mm_unconstrained)
hm=$(json_num "$L/hil-metrics.json" mean_error_mm_mesh)
du=$(json_num "$L/direct.json" mean_error_mm_unconstrained)
dm=$(json_num "$L/direct.json" mean_error_mm_mesh)
hd=$(grep -c '"dataset": [0-9]*' "$L/hil.json") || hd=0
echo "calibrate-skin, all datasets, mean taxel error (mm)   unconstrained   mesh"
printf '%-52s %13.2f %6.2f\n' "hil (boards, CAN, skinwbc-skin-record)" "$hu" "$hm" "direct (the same pokes, direct mode's model)" "$du" "$dm" "thesis (Fig. 2.9)" "$tu" "$tm"
check "the recording holds the 7 poses ($hd datasets)" eq "$hd" 7
check_hil "$run" "$L/hil-metrics.json"
if [ -n "${SKINWBC_RESULTS:-}" ] && [ "$fail" -eq 0 ] && ! rescoring; then
  mkdir -p "$SKINWBC_RESULTS"
  printf '{"hil": {"mean_error_mm_unconstrained": %s, "mean_error_mm_mesh": %s}, "direct": {"mean_error_mm_unconstrained": %s, "mean_error_mm_mesh": %s}, "thesis": {"mean_error_mm_unconstrained": %s, "mean_error_mm_mesh": %s}, "pokes_per_minute": %s}\n' \
    "$hu" "$hm" "$du" "$dm" "$tu" "$tm" "$ppm" > "$L/summary.json"
  provenance "$L/summary.json" "$SKINWBC_RESULTS/calibrate-skin-hil.json"
  provenance "$L/hil.json" "$SKINWBC_RESULTS/calibrate-skin-hil-table.json"
  echo "wrote $SKINWBC_RESULTS/calibrate-skin-hil.json"
fi
finish
