# Baseline of scenario 'li_mason_2014_optimal_hbt' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 12.87208141958763
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat1
  value: 12.856641404158836
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat2
  value: 12.825995763231731
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat3
  value: 12.826320978229887
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat4
  value: 12.874709674354563
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 3510.221303678695
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 12.874709674354563
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 1.4911900939769112
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 1.4871717119667789
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.utility_deg_days
  value: 20153.141728296516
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
  value: 3659.2158141363066
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.altitude_spent_km
  value: 13.95217223810505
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
  value: 30.65253477814236
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.utility_deg_days
  value: 21872.45730211872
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
  value: 0.9213935796022489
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
  value: 0.14218013639850824
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 18.5132547467947
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 18.514812585548498
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 18.50880990602309
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 18.514443604799453
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.max_altitude_drop_km
  value: 12.874709674354563
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 29.532744708351856
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 29.2892398958802
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 29.559118700043655
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 29.494948753287645
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 28.8275686599618
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 3972.9531344796746
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 29.559118700043655
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 34.83519676775905
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 26.897471028413573
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 16214.308194906136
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
  value: 3659.2158141363066
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 13.95217223810505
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
  value: 30.65253477814236
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 21872.45730211872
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
  value: 0.7413116857855521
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
  value: 0.3659753234933305
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 50.29629083536565
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 23.334135992627125
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 47.41209871292813
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 54.83519676781725
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.max_altitude_drop_km
  value: 29.559118700043655
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
