# Baseline of scenario 'li_mason_2014_optimal_inverse-parabolic' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 12.26753685299991
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat1
  value: 12.27839546094674
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat2
  value: 12.326521135895746
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat3
  value: 12.340898889154232
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat4
  value: 12.311277415677978
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 3829.087757935397
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 12.340898889154232
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 1.4869594969204627
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 1.4863210134683478
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.utility_deg_days
  value: 20545.548875058237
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
  value: 3906.149799154968
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.planned.altitude_spent_km
  value: 13.351670763261609
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.planned.final_error_max_deg
  value: 0.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.planned.final_error_rms_deg
  value: 0.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.planned.time_to_target_days
  value: 30.58809127390177
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.planned.utility_deg_days
  value: 22198.290260206977
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.target_deg
  value: 20.0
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
  value: 0.9255464557956757
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.window_days
  value: 60.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.duration_days
  value: 60.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_raan_spread_deg
  value: 0.19933963579256897
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 18.5144000306027
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 18.51383030897705
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 18.513040503079537
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 18.513445441552904
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.max_altitude_drop_km
  value: 12.340898889154232
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 28.044700895256028
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 28.012584272699314
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 27.91201842823375
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 28.027914382995732
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 28.085954907453925
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 1748.1453149695953
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 28.085954907453925
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 19.67214431386674
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 19.298616922516516
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 14246.353472388397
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
  value: 3906.149799154968
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 13.351670763261609
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.planned.final_error_max_deg
  value: 0.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.planned.final_error_rms_deg
  value: 0.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.planned.time_to_target_days
  value: 30.58809127390177
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 22198.290260206977
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.target_deg
  value: 20.0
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
  value: 0.641777060548066
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.window_days
  value: 60.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.duration_days
  value: 60.0
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_raan_spread_deg
  value: 0.3358211521691601
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 39.67214431386674
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 39.459599344525486
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 39.22493312723236
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 38.82761637028307
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.max_altitude_drop_km
  value: 28.085954907453925
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
