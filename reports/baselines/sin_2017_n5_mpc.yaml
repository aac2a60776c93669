# Baseline of scenario 'sin_2017_n5_mpc' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 7.627431781589621
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat1
  value: 7.634131736486779
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat2
  value: 7.613497896139961
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat3
  value: 7.605214922551568
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.altitude_drop_km.sat4
  value: 7.605019908688519
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 6582.317962269805
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 7.634131736486779
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 17.96963910170598
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 9.00565171842884
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.achieved.utility_deg_days
  value: 219537.68841211993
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
  value: 7150.895743432909
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.comparison.planned.altitude_spent_km
  value: 8.12260677235281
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
  value: 0.08388490179466021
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
  value: 258480.0613618176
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
  value: 0.8493409017913124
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
  value: 0.0037992217115466777
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 66.89851003442891
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 67.61952911736444
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 66.92947507050121
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 68.58284667599946
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: constant.max_altitude_drop_km
  value: 7.634131736486779
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 2.146509800181775
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 2.254187389569779
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 2.3477814695252164
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 2.432807506609606
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 2.4850653503408466
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 0.33462537375717266
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 2.4850653503408466
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 215.7588401658577
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 107.88707317416154
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 235180.20211861384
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
  value: 7150.895743432909
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 8.12260677235281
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
  value: 0.08388490179466021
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
  value: 258480.0613618176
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
  value: 0.9098581951720103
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
  value: 0.0012504837094534337
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 15.87593132542679
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 18.56527052441379
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 17.946086982265115
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 19.853871002036612
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
- metric: nrlmsise00.max_altitude_drop_km
  value: 2.4850653503408466
  tolerance: 0.001
  why: 'Round 11 (session 18): the space weather''s jumps as integrator step ends
    instead of date detectors (bf9cd4c) and the shadow checks at the geometry''s pace
    (a7412a2); NRLMSISE-00 achieved metrics moved at the integrator''s noise'
