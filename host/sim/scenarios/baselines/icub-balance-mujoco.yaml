# Our measured figures for ../icub-balance-mujoco.yaml's metrics, written by `skinwbc-scenario icub-balance-mujoco --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../icub-balance-mujoco.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: 93ec280
date: 2026-12-21
direct:
  back_forth.com_rmse_mm: 0.321376
  back_forth.qp_fallbacks: 0
  side_swing.com_rmse_mm: 1.03691
  side_swing.qp_fallbacks: 0
  side_swing_2cm.com_rmse_mm: 0.521059
  side_swing_2cm.qp_fallbacks: 0
hil:
  side_swing_2cm.base_drop_mm: {mean: 0.944, sigma: 0, runs: 3}
  side_swing_2cm.com_rmse_mm: {mean: 3.01341, sigma: 0, runs: 3}
  side_swing_2cm.qp_fallbacks: {mean: 0, sigma: 0, runs: 3}
