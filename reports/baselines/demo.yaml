# Baseline of scenario 'demo' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 3.350809855668558
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.altitude_drop_km.sat1
  value: 2.993947024076988
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.altitude_drop_km.sat2
  value: 2.6417275552403225
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.altitude_drop_km.sat3
  value: 2.2959198694616134
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.altitude_drop_km.sat4
  value: 1.9578037295823378
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 30.824934464522382
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: constant.comparison.achieved.altitude_spent_km
  value: 3.350809855668558
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: constant.comparison.achieved.final_error_max_deg
  value: 0.43259705468517495
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 0.25957625253299915
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: constant.comparison.achieved.time_to_target_days
  value: 9.845833333333333
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: constant.comparison.achieved.utility_deg_days
  value: 3996.106356034522
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: constant.comparison.has_plan
  value: 0.0
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: constant.comparison.target_deg
  value: 4.0
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: constant.comparison.tolerance_deg
  value: 0.5
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: constant.comparison.window_days
  value: 10.0
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: constant.duration_days
  value: 10.0
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.final_raan_spread_deg
  value: 0.019891496289936583
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 3.567402945314825
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 3.7409229650656926
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 3.9143615685170516
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 4.089018317310547
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.max_altitude_drop_km
  value: 3.350809855668558
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 6.9339381476420385
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 6.13014951963487
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 5.3380291819830745
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 4.588366974319797
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 3.8830159396920862
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 86.68860749680715
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 6.9339381476420385
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 3.976509529296891
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 3.846320452054737
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 3799.359146522528
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: nrlmsise00.comparison.has_plan
  value: 0.0
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: nrlmsise00.comparison.target_deg
  value: 4.0
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: nrlmsise00.comparison.tolerance_deg
  value: 0.5
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: nrlmsise00.comparison.window_days
  value: 10.0
  tolerance: 0.001
  why: accepted from run of 2026-12-17T03:06:46.497832Z (dragval 0.1.0, Orekit 13.1.9)
- metric: nrlmsise00.duration_days
  value: 10.0
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.final_raan_spread_deg
  value: 0.04054967722483127
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 7.790442654266371
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 7.976509529296891
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 7.84851139215607
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 7.76637764863699
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.max_altitude_drop_km
  value: 6.9339381476420385
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
