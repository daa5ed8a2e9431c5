# Our measured figures for ../icub-forearm-force.yaml's metrics, written by `skinwbc-scenario icub-forearm-force --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../icub-forearm-force.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: 3c3365f
date: 2026-12-21
direct:
  feedforward_no_skin.force_error_N: 2.64682
  feedforward_skin.force_error_N: 0.193486
  feedforward_skin.localisation_error_mm: 3.21144
  no_skin.force_error_N: 1.45803
  no_skin.position_error_cm: 1.31161
  no_skin_tripod.force_error_N: 1.81315
  no_skin_tripod.position_error_cm: 1.54689
  skin.force_error_N: 1.38307
  skin.position_error_cm: 1.27937
  skin_tripod.force_error_N: 1.67525
  skin_tripod.localisation_error_mm: 10.1805
  skin_tripod.position_error_cm: 1.55185
hil:
  no_skin.force_error_N: {mean: 2.56662, sigma: 5.42709e-05, runs: 3}
  skin.force_error_N: {mean: 0.140715, sigma: 0, runs: 3}
