# Our measured figures for ../icub-wall-push-mujoco.yaml's metrics, written by `skinwbc-scenario icub-wall-push-mujoco --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../icub-wall-push-mujoco.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: 8faaf78
date: 2026-12-21
direct:
  equality.com_rmse_mm: 0.805523
  equality.force_rmse_N: 0.144753
  qp.com_rmse_mm: 0.805705
  qp.force_rmse_N: 0.14474
  qp.qp_fallbacks: 0
hil:
  nominal.base_drop_mm: {mean: 1.127, sigma: 0, runs: 3}
  nominal.com_rmse_mm: {mean: 5.86553, sigma: 0.0044456, runs: 3}
  nominal.final_force_error_N: {mean: 0.1, sigma: 1.69967e-17, runs: 3}
  nominal.force_rmse_N: {mean: 0.266469, sigma: 0.000446869, runs: 3}
