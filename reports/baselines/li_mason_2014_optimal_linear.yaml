# Baseline of scenario 'li_mason_2014_optimal_linear' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 12.757184798299932
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat1
  value: 12.74254547487817
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat2
  value: 12.711407147206955
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat3
  value: 12.74000963520757
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat4
  value: 12.783805109335844
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 3435.5895808718587
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 12.783805109335844
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 1.487652381358199
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 1.486119960392718
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.utility_deg_days
  value: 20002.111844153173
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
  value: 3708.403766758315
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.planned.altitude_spent_km
  value: 13.838230635101354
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
  value: 25.536703120689097
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.planned.utility_deg_days
  value: 21837.678716736333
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
  value: 0.9159449639133858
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
  value: 0.15496799281459062
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 18.512347618641797
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 18.513765611918643
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 18.51420294813579
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 18.51520540029742
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.max_altitude_drop_km
  value: 12.783805109335844
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 29.27651048768257
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 29.152633687017442
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 29.136501614701046
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 28.85025445518113
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 28.564097103076165
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 840.9414199235637
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 29.27651048768257
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 27.062316110241227
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 23.913566066869638
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 13058.050071434489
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
  value: 3708.403766758315
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 13.838230635101354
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
  value: 25.536703120689097
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 21837.678716736333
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
  value: 0.5979596201965751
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
  value: 0.36283220463195676
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 42.0351823628298
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 41.80948560422985
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 44.36929811880691
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 47.062316110299435
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.max_altitude_drop_km
  value: 29.27651048768257
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
