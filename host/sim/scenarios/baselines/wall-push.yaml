# Our measured figures for ../wall-push.yaml's metrics, written by `skinwbc-scenario wall-push --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../wall-push.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: 835dd45
date: 2026-12-17
direct:
  equality.com_rmse_mm: 0.027225
  equality.force_rmse_N: 0.00693347
  qp.com_rmse_mm: 0.0272242
  qp.force_rmse_N: 0.00693343
  qp.qp_fallbacks: 0
