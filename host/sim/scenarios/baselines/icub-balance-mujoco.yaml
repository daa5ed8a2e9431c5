# Our measured figures for ../icub-balance-mujoco.yaml's metrics, written by `skinwbc-scenario icub-balance-mujoco --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../icub-balance-mujoco.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: 94c8500
date: 2026-12-21
direct:
  back_forth.com_rmse_mm: 0.321376
  back_forth.qp_fallbacks: 0
  side_swing.com_rmse_mm: 1.03691
  side_swing.qp_fallbacks: 0
