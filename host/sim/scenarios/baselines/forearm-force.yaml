# Our measured figures for ../forearm-force.yaml's metrics, written by `skinwbc-scenario forearm-force --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../forearm-force.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: 81bc70a
date: 2026-12-20
direct:
  feedforward_no_skin.force_error_N: 3.7915
  feedforward_skin.force_error_N: 0.0303266
  feedforward_skin.localisation_error_mm: 1.02927
  no_skin.force_error_N: 1.3599
  no_skin.position_error_cm: 0.839818
  no_skin_tripod.force_error_N: 1.62004
  no_skin_tripod.position_error_cm: 0.940386
  skin.force_error_N: 1.24912
  skin.position_error_cm: 0.644118
  skin_tripod.force_error_N: 1.51395
  skin_tripod.localisation_error_mm: 6.58336
  skin_tripod.position_error_cm: 0.705682
hil:
  no_skin.force_error_N: 3.92782
  parallel.force_error_N: 1.9303
  parallel.position_error_cm: 1.70147
  skin.force_error_N: 0.060382
  skin_reset.force_error_N: {mean: 0.104051, sigma: 0.0963364, runs: 5}
