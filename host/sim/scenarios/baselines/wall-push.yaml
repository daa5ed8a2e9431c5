# Our measured figures for ../wall-push.yaml's metrics, written by `skinwbc-scenario wall-push --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../wall-push.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: 8faaf78
date: 2026-12-21
direct:
  equality.com_rmse_mm: 0.027225
  equality.force_rmse_N: 0.00693347
  qp.com_rmse_mm: 0.0272242
  qp.force_rmse_N: 0.00693343
  qp.qp_fallbacks: 0
hil:
  lossy.base_drop_mm: {mean: 1.509, sigma: 0, runs: 4}
  lossy.com_rmse_mm: {mean: 2.43303, sigma: 0.00710069, runs: 4}
  lossy.final_force_error_N: {mean: 0.018225, sigma: 0.0113509, runs: 4}
  lossy.force_rmse_N: {mean: 0.0314524, sigma: 0.00130466, runs: 4}
  lossy.frames_dropped: {mean: 2129.25, sigma: 29.6015, runs: 4}
  nominal.base_drop_mm: 1.388
  nominal.com_rmse_mm: 2.47009
  nominal.final_force_error_N: 0.0219
  nominal.force_rmse_N: 0.0315544
  sim-master.base_drop_mm: {mean: 1.283, sigma: 0, runs: 4}
  sim-master.com_rmse_mm: {mean: 2.45683, sigma: 0, runs: 4}
  sim-master.final_force_error_N: {mean: 0.0076, sigma: 0, runs: 4}
  sim-master.force_rmse_N: {mean: 0.033301, sigma: 0, runs: 4}
