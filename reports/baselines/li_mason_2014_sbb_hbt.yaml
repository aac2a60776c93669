# Baseline of scenario 'li_mason_2014_sbb_hbt' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 12.88921843348271
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat1
  value: 12.872381253482672
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat2
  value: 12.843030485440067
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat3
  value: 12.839138600817023
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat4
  value: 12.887123802921451
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 3517.997976441644
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 12.88921843348271
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 1.489513408683706
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 1.4866036455042992
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.utility_deg_days
  value: 20155.670657113253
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
  value: 3628.661577577561
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.altitude_spent_km
  value: 13.968387101436747
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.final_error_max_deg
  value: 3.4730182960629463e-06
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.final_error_rms_deg
  value: 1.8498572158908656e-06
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.time_to_target_days
  value: 25.4375
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.utility_deg_days
  value: 21836.47506471569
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
  value: 0.9230276680361129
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
  value: 0.1404219275469245
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 18.510486591316294
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 18.5164221295272
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 18.51327312499052
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 18.51340950425947
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.max_altitude_drop_km
  value: 12.88921843348271
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 29.564767837757245
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 29.390777088395225
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 29.5209551722819
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 29.575874151481912
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 28.90740819253824
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 3818.35794102659
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 29.575874151481912
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 39.22747801028891
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 26.046715116790757
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 16052.474483200642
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
  value: 3628.661577577561
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 13.968387101436747
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.final_error_max_deg
  value: 3.4730182960629463e-06
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.final_error_rms_deg
  value: 1.8498572158908656e-06
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.time_to_target_days
  value: 25.4375
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 21836.47506471569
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
  value: 0.7351220577326107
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
  value: 0.3625361175832609
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 47.351924314163625
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 29.462256122205872
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 38.36486830457579
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 59.227478010288905
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.max_altitude_drop_km
  value: 29.575874151481912
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
