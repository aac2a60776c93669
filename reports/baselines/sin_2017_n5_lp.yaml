# Baseline of scenario 'sin_2017_n5_lp' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 7.786787375431231
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat1
  value: 7.83242796806735
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat2
  value: 7.725243440959275
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat3
  value: 7.685209153783035
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat4
  value: 7.632537434204096
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 7261.420465696819
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 7.83242796806735
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 1.5424695374676958
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 0.8684405147390947
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.utility_deg_days
  value: 219602.67050020726
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.has_plan
  value: 1.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.planned.acquisition_deg_days
  value: 7349.3041327050605
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.planned.altitude_spent_km
  value: 7.941938476295036
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.planned.final_error_max_deg
  value: 0.1000000000349246
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.planned.final_error_rms_deg
  value: 0.08944271910519784
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.planned.time_to_target_days
  value: 70.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.planned.utility_deg_days
  value: 259500.96490852587
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.target_deg
  value: 72.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.tolerance_deg
  value: 0.5
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.utility_ratio
  value: 0.8462499188687689
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.window_days
  value: 71.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.duration_days
  value: 71.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_raan_spread_deg
  value: 0.004156885538905215
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 73.5424695374677
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 72.25404239544878
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 71.33428768604062
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 71.08483737701317
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.max_altitude_drop_km
  value: 7.83242796806735
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 2.2041877676310833
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 2.254827483513509
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 2.3436975851045645
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 2.3746349617431406
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 2.504008379869447
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 0.42857657927979853
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 2.504008379869447
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 210.38963791611604
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 105.19985931877815
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 234934.8927215815
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.has_plan
  value: 1.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.planned.acquisition_deg_days
  value: 7349.3041327050605
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 7.941938476295036
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.planned.final_error_max_deg
  value: 0.1000000000349246
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.planned.final_error_rms_deg
  value: 0.08944271910519784
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.planned.time_to_target_days
  value: 70.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 259500.96490852587
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.target_deg
  value: 72.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.tolerance_deg
  value: 0.5
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.utility_ratio
  value: 0.9053334071586057
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.window_days
  value: 71.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.duration_days
  value: 71.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_raan_spread_deg
  value: 0.0013822445302078476
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 18.764837550697848
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 21.031754407042172
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 19.842292391404044
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 17.971477734681685
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.max_altitude_drop_km
  value: 2.504008379869447
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
