# Our measured figures for ../icub-squat.yaml's metrics, written by `skinwbc-scenario icub-squat --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../icub-squat.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: 3943b6c
date: 2026-12-21
direct:
  squat.com_xy_rmse_mm: 0.0328686
  squat.com_z_rmse_mm: 0.131903
  squat.qp_fallbacks: 0
