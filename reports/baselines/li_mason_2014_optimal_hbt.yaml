# Baseline of scenario 'li_mason_2014_optimal_hbt' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 12.8718767000355
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat1
  value: 12.856475735136883
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat2
  value: 12.825846481086955
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat3
  value: 12.826099190032437
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat4
  value: 12.874505461127228
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 3510.2753133153087
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 12.874505461127228
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 1.4880725279217586
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 1.4863364303948563
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.utility_deg_days
  value: 20153.258437605567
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
  value: 3659.215814095362
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.planned.altitude_spent_km
  value: 13.952172237981358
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
  value: 30.65253477676675
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.planned.utility_deg_days
  value: 21872.457302118153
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
  value: 0.9213989155052049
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
  value: 0.14219805586475331
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 18.5136785528739
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 18.514359241293278
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 18.514690543699544
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 18.51192747207824
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.max_altitude_drop_km
  value: 12.874505461127228
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 29.532557079871367
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 29.289087935994758
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 29.558791587724045
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 29.495115614867245
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 28.827342999990833
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 3972.9463436653537
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 29.558791587724045
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 34.85388384835096
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 26.897766410365318
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 16214.343828158248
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
  value: 3659.215814095362
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 13.952172237981358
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
  value: 30.65253477676675
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 21872.457302118153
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
  value: 0.7413133149236063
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
  value: 0.36598108825370446
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 50.29462110082386
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 23.341258361469954
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 47.390473838022444
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 54.85388384835096
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.max_altitude_drop_km
  value: 29.558791587724045
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
