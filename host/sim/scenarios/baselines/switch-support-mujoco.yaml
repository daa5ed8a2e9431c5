# Our measured figures for ../switch-support-mujoco.yaml's metrics, written by `skinwbc-scenario switch-support-mujoco --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../switch-support-mujoco.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: 81bc70a
date: 2026-12-20
direct:
  switch.com_rmse_mm: 0.0288602
  switch.engaged_to_N: -99.6682
  switch.force_rmse_N: 2.0715
  switch.max_torque_jump_Nm: 0.0360426
  switch.qp_fallbacks: 0
  switch.released_from_N: -99.6549
hil:
  nominal.base_drop_mm: 5.357
  nominal.com_rmse_mm: 2.84468
  nominal.force_at_release_N: 97.5032
  nominal.force_engaged_N: 97.7219
  nominal.force_released_N: 1.87465
  nominal.qp_fallbacks: 0
