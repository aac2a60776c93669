# Baseline of scenario 'li_mason_2014_optimal_linear' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 12.75738992920742
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat1
  value: 12.742691412421664
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat2
  value: 12.711459539573298
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat3
  value: 12.740225370152075
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.altitude_drop_km.sat4
  value: 12.783906255479451
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 3435.624340165673
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 12.783906255479451
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 1.492860737198498
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 1.4854134524114688
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.achieved.utility_deg_days
  value: 20002.084068012766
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
  value: 3708.403766758315
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.altitude_spent_km
  value: 13.838230635101354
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
  value: 25.536703120689097
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.comparison.planned.utility_deg_days
  value: 21837.678716736333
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
  value: 0.9159436919768962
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
  value: 0.15496635250633517
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 18.51404870051192
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 18.51651495945407
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 18.507139262801502
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 18.520675766514614
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: constant.max_altitude_drop_km
  value: 12.783906255479451
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 29.27673345499352
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 29.152848921728946
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 29.136665619308587
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 28.85048456835011
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 28.564331700761613
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 840.9819731857531
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 29.27673345499352
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 27.059703510371037
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 23.912986060192527
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 13058.040313193771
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
  value: 3708.403766758315
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 13.838230635101354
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
  value: 25.536703120689097
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 21837.678716736333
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
  value: 0.5979591733431873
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
  value: 0.36282743877472967
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 42.03653979249066
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 41.81130908813793
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 44.36706311855232
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 47.059703510429244
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
- metric: nrlmsise00.max_altitude_drop_km
  value: 29.27673345499352
  tolerance: 0.001
  why: 'accepted 2026-12-17 (dragval e177199, Orekit 13.1.9): same code and data give
    the same bits; 1e-3 (deg, km, days, deg*d) absorbs platform rounding of IPOPT/HiGHS
    and the integrator yet flags any real change of plan or replay'
