# Our measured figures for ../table-5-3.yaml's metrics, written by `skinwbc-scenario table-5-3 --update-baseline`
# (and --mode hil --results ... for the runs over vcan). Every bound in ../table-5-3.yaml stays within 3x of its
# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).
# Commit a change to this file on purpose, and say why.
commit: 835dd45
date: 2026-12-17
direct:
  tsid.err_F_N: 0.00111541
  tsid.err_P_deg: 15.0087
  tsid.err_T1_mm: 0.0401369
  tsid.err_T2_mm: 0.0509064
  uf.err_F_N: 0.000959932
  uf.err_P_deg: 13.6047
  uf.err_T1_mm: 21.2197
  uf.err_T2_mm: 0.441989
  wbcf.err_F_N: 0.00123439
  wbcf.err_P_deg: 15.0135
  wbcf.err_T1_mm: 0.0490791
  wbcf.err_T2_mm: 0.052907
