# Our measured figures for ../switch-support.yaml's metrics, written by `skinwbc-scenario switch-support --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../switch-support.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: 835dd45
date: 2026-12-17
direct:
  switch.com_rmse_mm: 0.0338301
  switch.force_rmse_N: 0.0196408
  switch.max_torque_jump_Nm: 0.198674
  switch.qp_fallbacks: 0
