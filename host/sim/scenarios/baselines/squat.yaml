# Our measured figures for ../squat.yaml's metrics, written by `skinwbc-scenario squat --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../squat.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: 835dd45
date: 2026-12-17
direct:
  squat.com_xy_rmse_mm: 0.0341168
  squat.com_z_rmse_mm: 0.116567
