#!/usr/bin/env bash
# HIL scenario calibrate-skin (§2.3, Table 2.1): skinwbc-poke-sim holds the arm in the 7 poses and
# pokes the forearm, as the lock step's clock; the physics go through the posix skin and F/T
# boards' own firmware (baselines and compensation, 6x6 calibration) onto vcan0, where
# skinwbc-skin-record records the dataset; skinwbc-calibrate then calibrates it. The same pokes go
# through direct mode's sensor model (poke-sim --direct) and are calibrated too.
# Run as `skinwbc-scenario calibrate-skin --mode hil` (host/sim/scenarios/calibrate-skin.yaml: the
# boards, the bounds and the tolerance asserted here).
# Usage (inside the bench, the skin board 2 and the F/T board 5 started in lock step on the sensor
# channel): scenario-calibrate-skin.sh [POKES_PER_MINUTE]. Writes $SKINWBC_RESULTS/calibrate-skin-hil.json if set.
set -uo pipefail
: "${SKINWBC_BENCH_LOGS:?}" "${SKINWBC_BIN:?}"
source "$(dirname "$0")/scenario-common.sh"
ppm=${1:-20}
B=$SKINWBC_BIN/host
SCN=${SKINWBC_SCENARIO:-calibrate-skin}  # the scenario file
sget() { "$B/sim/skinwbc-scenario" "$SCN" --get "$1" || { echo "scenario-calibrate-skin.sh: $SCN has no $1" >&2; exit 2; }; }
mu=$(sget max.hil_rate.mean_error_mm_unconstrained) mm=$(sget max.hil_rate.mean_error_mm_mesh) tol=$(sget hil.tolerance.mean_error_mm)
tu=$(sget thesis.hil_rate.mean_error_mm_unconstrained) tm=$(sget thesis.hil_rate.mean_error_mm_mesh)
"$B/apps/skin_record/skinwbc-skin-record" --can vcan0 -o "$L/pokes-hil.txt" --idle-s 3 --full-scale 100 100 100 10 10 10 > "$L/record.log" 2>&1 &
rec=$!
for _ in $(seq 50); do grep -q recording "$L/record.log" && break; sleep 0.1; done
# A UML stall, made: the F/T board stopped for 1.5 s, 5 s into the pokes. poke-sim waits for its
# answer (a late one would be labelled with the next SYNC, and the skin sample left unpaired).
( for _ in $(seq 600); do grep -q poking "$L/poke.log" 2>/dev/null && break; sleep 0.1; done
  sleep 5; pkill -STOP -f 'skinwbc-ft-board --address 5' && sleep 1.5 && pkill -CONT -f 'skinwbc-ft-board --address 5' &&
    echo "scenario-calibrate-skin.sh: the F/T board stopped for 1.5 s" ) &
stall=$!
"$B/apps/poke_sim/skinwbc-poke-sim" --can vcan0 --pokes-per-minute "$ppm" --ft-full-scale 100 100 100 10 10 10 --direct "$L/pokes-direct.txt" \
  --reference "$L/true.taxels" --mesh "$L/mesh.txt" 2>&1 | tee "$L/poke.log"
check "poke-sim played every event" "[ ${PIPESTATUS[0]} -eq 0 ]"
wait "$stall"
check "the F/T board was stopped for 1.5 s while poking" "[ $? -eq 0 ]"
wait "$rec"
check "the recorder stopped by itself" "[ $? -eq 0 ]"
tail -n 1 "$L/record.log"
played=$(grep -o 'played [0-9]* events' "$L/poke.log" | awk '{print $2}')
read -r events unpaired lost_skin lost_ft lost_sync <<< "$(sed -n 's/.*wrote \([0-9]*\) events.* \([0-9]*\) without their F\/T sample, \([0-9]*\) skin and \([0-9]*\) F\/T samples and \([0-9]*\) SYNCs lost/\1 \2 \3 \4 \5/p' "$L/record.log")"
check "nothing lost (skin ${lost_skin:-?}, F/T ${lost_ft:-?}, SYNC ${lost_sync:-?}), none unpaired after the warm-up (${unpaired:-?})" "[ '${lost_skin:-1}' = 0 ] && [ '${lost_ft:-1}' = 0 ] && [ '${lost_sync:-1}' = 0 ] && [ '${unpaired:-9}' -le 1 ]"
# Every played event is one skin sample, plus the warm-up's and the tail's rest samples.
check "an event recorded for each played (${events:-0} recorded, ${played:-?} played)" "[ '${events:-0}' -ge '${played:-1}' ] && [ '${events:-0}' -le \$(( ${played:-0} + 10 )) ]"
C=$B/estimation/apps/skinwbc-calibrate
"$C" "$L/pokes-hil.txt" --mesh "$L/mesh.txt" -o "$L/taxels-hil.txt" --reference "$L/true.taxels" --json "$L/hil.json" | tee "$L/hil.txt"
"$C" "$L/pokes-direct.txt" --mesh "$L/mesh.txt" -o "$L/taxels-direct.txt" --reference "$L/true.taxels" --json "$L/direct.json" > "$L/direct.txt"
hu=$(json_num "$L/hil.json" mean_error_mm_unconstrained) hm=$(json_num "$L/hil.json" mean_error_mm_mesh)
du=$(json_num "$L/direct.json" mean_error_mm_unconstrained) dm=$(json_num "$L/direct.json" mean_error_mm_mesh)
hd=$(grep -o '"dataset": [0-9]*' "$L/hil.json" | wc -l)
echo "calibrate-skin, all datasets, mean taxel error (mm)   unconstrained   mesh"
printf '%-52s %13.2f %6.2f\n' "hil (boards, CAN, skinwbc-skin-record)" "$hu" "$hm" "direct (the same pokes, direct mode's model)" "$du" "$dm" "thesis (Fig. 2.9)" "$tu" "$tm"
check "the recording holds the 7 poses ($hd datasets)" "[ '$hd' -eq 7 ]"
check "hil within the file's bounds, 2x the thesis's (unconstrained $hu <= $mu mm, mesh $hm <= $mm mm)" "awk -v u='$hu' -v m='$hm' -v a='$mu' -v b='$mm' 'BEGIN { exit !(u <= a && m <= b) }'"
# Agreement with direct mode on the same pokes: the boards' 8 bits, their compensation and the
# skin model's noise differ from direct mode's model (docs/scenarios.md).
check "hil agrees with direct mode (within $tol mm: $hu vs $du, $hm vs $dm)" "awk -v a='$hu' -v b='$du' -v c='$hm' -v d='$dm' -v t='$tol' 'BEGIN { x = a - b; y = c - d; exit !(x <= t && x >= -t && y <= t && y >= -t) }'"
if [ -n "${SKINWBC_RESULTS:-}" ]; then
  mkdir -p "$SKINWBC_RESULTS"
  printf '{"hil": {"mean_error_mm_unconstrained": %s, "mean_error_mm_mesh": %s}, "direct": {"mean_error_mm_unconstrained": %s, "mean_error_mm_mesh": %s}, "thesis": {"mean_error_mm_unconstrained": %s, "mean_error_mm_mesh": %s}, "pokes_per_minute": %s, "events": %s}\n' \
    "$hu" "$hm" "$du" "$dm" "$tu" "$tm" "$ppm" "${events:-0}" > "$SKINWBC_RESULTS/calibrate-skin-hil.json" && echo "wrote $SKINWBC_RESULTS/calibrate-skin-hil.json"
  cp "$L/hil.json" "$SKINWBC_RESULTS/calibrate-skin-hil-table.json"
fi
exit $fail
