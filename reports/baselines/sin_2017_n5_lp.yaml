# Baseline of scenario 'sin_2017_n5_lp' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 7.787031949006632
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat1
  value: 7.8327156398027
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat2
  value: 7.725534984852857
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat3
  value: 7.685581209914744
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat4
  value: 7.632916780939013
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 7261.407166402815
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 7.8327156398027
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 1.543430438498035
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 0.8682417913367471
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.utility_deg_days
  value: 219601.7160156004
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.has_plan
  value: 1.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.acquisition_deg_days
  value: 7349.3041327050605
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.altitude_spent_km
  value: 7.941938476295036
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.final_error_max_deg
  value: 0.1000000000349246
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.final_error_rms_deg
  value: 0.08944271910519784
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.time_to_target_days
  value: 70.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.utility_deg_days
  value: 259500.96490852587
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.target_deg
  value: 72.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.tolerance_deg
  value: 0.5
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.utility_ratio
  value: 0.8462462407144037
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.window_days
  value: 71.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.duration_days
  value: 71.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_raan_spread_deg
  value: 0.00415728866189485
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 73.54343043849804
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 72.2504485102254
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 71.3352667260333
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 71.08545447548386
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.max_altitude_drop_km
  value: 7.8327156398027
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 2.2044805323512264
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 2.255107186362693
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 2.3439825397454115
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 2.374965255463394
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 2.5043182706485823
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 0.42860808785232846
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 2.5043182706485823
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 210.38936165900668
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 105.19972330992647
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 234933.64776796274
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.has_plan
  value: 1.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.acquisition_deg_days
  value: 7349.3041327050605
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 7.941938476295036
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.final_error_max_deg
  value: 0.1000000000349246
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.final_error_rms_deg
  value: 0.08944271910519784
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.time_to_target_days
  value: 70.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 259500.96490852587
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.target_deg
  value: 72.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.tolerance_deg
  value: 0.5
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.utility_ratio
  value: 0.9053286096673162
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.window_days
  value: 71.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.duration_days
  value: 71.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_raan_spread_deg
  value: 0.0013827245144078584
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 18.76483053318225
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 21.03338179923594
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 19.840437031467445
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 17.971988977107685
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.max_altitude_drop_km
  value: 2.5043182706485823
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
