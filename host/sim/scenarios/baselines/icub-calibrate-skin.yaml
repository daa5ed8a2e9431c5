# Our measured figures for ../icub-calibrate-skin.yaml's metrics, written by `skinwbc-scenario icub-calibrate-skin --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../icub-calibrate-skin.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: 9398ef5
date: 2026-12-21
direct:
  table_2_1.datasets: 7
  table_2_1.max_error_mm_unconstrained: 56.6078
  table_2_1.mean_error_mm_unconstrained: 10.2678
  table_2_1.single_dataset_mean_mm_max: 35.9622
  table_2_1.single_dataset_mean_mm_min: 13.2011
