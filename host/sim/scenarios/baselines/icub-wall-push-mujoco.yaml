# Our measured figures for ../icub-wall-push-mujoco.yaml's metrics, written by `skinwbc-scenario icub-wall-push-mujoco --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../icub-wall-push-mujoco.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: 94c8500
date: 2026-12-21
direct:
  equality.com_rmse_mm: 0.805523
  equality.force_rmse_N: 0.144753
  qp.com_rmse_mm: 0.805705
  qp.force_rmse_N: 0.14474
  qp.qp_fallbacks: 0
