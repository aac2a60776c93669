# Baseline of scenario 'li_mason_2014_optimal_inverse-parabolic' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 12.267699674998767
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat1
  value: 12.27858679972087
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat2
  value: 12.326666909076266
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat3
  value: 12.341103759306861
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat4
  value: 12.3114985544089
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 3829.0869410221944
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 12.341103759306861
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 1.4879766718368046
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 1.4867043095158066
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.utility_deg_days
  value: 20545.4979770147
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
  value: 3906.149799154968
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.altitude_spent_km
  value: 13.351670763261609
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.final_error_max_deg
  value: 0.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.final_error_rms_deg
  value: 0.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.time_to_target_days
  value: 30.58809127390177
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.utility_deg_days
  value: 22198.290260206977
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.target_deg
  value: 20.0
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
  value: 0.925544162914425
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.window_days
  value: 60.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.duration_days
  value: 60.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_raan_spread_deg
  value: 0.199331659207985
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 18.512601964524947
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 18.51590755750658
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 18.512023328163195
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 18.512653051235247
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.max_altitude_drop_km
  value: 12.341103759306861
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 28.04484975469768
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 28.012920489819408
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 27.912181581261393
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 28.027976053712337
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 28.0861005814686
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 1748.2288075735419
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 28.0861005814686
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 19.667924785753712
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 19.298230877381616
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 14246.40261211654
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
  value: 3906.149799154968
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 13.351670763261609
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.final_error_max_deg
  value: 0.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.final_error_rms_deg
  value: 0.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.time_to_target_days
  value: 30.58809127390177
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 22198.290260206977
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.target_deg
  value: 20.0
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
  value: 0.6417792742198204
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.window_days
  value: 60.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.duration_days
  value: 60.0
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_raan_spread_deg
  value: 0.33581474589408344
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 39.66792478581192
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 39.465433454781305
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 39.22580764797749
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 38.82351761247264
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.max_altitude_drop_km
  value: 28.0861005814686
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
