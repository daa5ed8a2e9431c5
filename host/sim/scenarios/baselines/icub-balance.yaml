# Our measured figures for ../icub-balance.yaml's metrics, written by `skinwbc-scenario icub-balance --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../icub-balance.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: a468759
date: 2026-12-21
direct:
  back_forth.com_rmse_mm: 0.0303099
  back_forth.qp_fallbacks: 0
  side_swing.com_rmse_mm: 0.0448991
  side_swing.qp_fallbacks: 0
