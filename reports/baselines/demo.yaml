# Baseline of scenario 'demo' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 3.3508098326683466
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.altitude_drop_km.sat1
  value: 2.993947024323461
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.altitude_drop_km.sat2
  value: 2.641727561539483
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.altitude_drop_km.sat3
  value: 2.2959198697926695
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.altitude_drop_km.sat4
  value: 1.9578037287801635
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.duration_days
  value: 10.0
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.final_raan_spread_deg
  value: 0.019891496024449395
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 3.5674027179993573
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 3.7409228975666338
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 3.914361636612739
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 4.0890183270021225
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: constant.max_altitude_drop_km
  value: 3.3508098326683466
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 6.933938122227119
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 6.130149519846782
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 5.338029182160426
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 4.588366974513519
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 3.8830159401886704
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.duration_days
  value: 10.0
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.final_raan_spread_deg
  value: 0.040549676850488936
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 7.790442412624543
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 7.976509528976749
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 7.848511392949149
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 7.766377643769374
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
- metric: nrlmsise00.max_altitude_drop_km
  value: 6.933938122227119
  tolerance: 0.001
  why: 'accepted 2026-12-12: equinoctial 1e-4 m default; 71-day separation accuracy
    0.002 deg, so 1e-3 flags real changes'
