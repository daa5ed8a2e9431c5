# Our measured figures for ../icub-wall-push.yaml's metrics, written by `skinwbc-scenario icub-wall-push --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../icub-wall-push.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: efb8ba9
date: 2026-12-21
direct:
  qp.com_rmse_mm: 0.0205751
  qp.force_rmse_N: 0.00319724
  qp.qp_fallbacks: 0
