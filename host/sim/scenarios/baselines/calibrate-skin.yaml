# Our measured figures for ../calibrate-skin.yaml's metrics, written by `skinwbc-scenario calibrate-skin --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../calibrate-skin.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: 81bc70a
date: 2026-12-20
direct:
  hil_rate.mean_error_mm_mesh: 3.9231
  hil_rate.mean_error_mm_unconstrained: 7.36083
  table_2_1.datasets: 7
  table_2_1.max_error_mm_mesh: 4.21128
  table_2_1.max_error_mm_unconstrained: 10.2269
  table_2_1.mean_error_mm_mesh: 2.14344
  table_2_1.mean_error_mm_unconstrained: 3.81611
  table_2_1.single_dataset_mean_mm_max: 15.6145
hil:
  hil_rate.mean_error_mm_mesh: {mean: 4.3397, sigma: 0.0572708, runs: 10}
  hil_rate.mean_error_mm_unconstrained: {mean: 8.22945, sigma: 0.309448, runs: 10}
