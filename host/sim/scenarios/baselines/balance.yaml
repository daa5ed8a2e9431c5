# Our measured figures for ../balance.yaml's metrics, written by `skinwbc-scenario balance --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../balance.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: 835dd45
date: 2026-12-17
direct:
  back_forth.com_rmse_mm: 0.0304107
  side_swing.com_rmse_mm: 0.0427803
