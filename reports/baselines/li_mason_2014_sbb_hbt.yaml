# Baseline of scenario 'li_mason_2014_sbb_hbt' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 12.889007606314408
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat1
  value: 12.872204342555051
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat2
  value: 12.842881878095795
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat3
  value: 12.839006094368415
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat4
  value: 12.886935935820475
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 3518.0234705282455
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 12.889007606314408
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 1.489132221613545
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 1.4862076915156088
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.utility_deg_days
  value: 20155.76070134766
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.has_plan
  value: 1.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.acquisition_deg_days
  value: 3628.6636677741535
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.altitude_spent_km
  value: 13.968393346342054
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.final_error_max_deg
  value: 3.4691765904426575e-06
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.final_error_rms_deg
  value: 1.8478125578061158e-06
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.time_to_target_days
  value: 25.4375
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.utility_deg_days
  value: 21836.47506470609
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.target_deg
  value: 20.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.tolerance_deg
  value: 0.5
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.utility_ratio
  value: 0.9230317916065611
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.window_days
  value: 60.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.duration_days
  value: 60.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_raan_spread_deg
  value: 0.140435334717381
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 18.510867778386455
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 18.515672652923968
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 18.51269622007385
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 18.515938603435643
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.max_altitude_drop_km
  value: 12.889007606314408
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 29.564598623918755
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 29.390572854747916
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 29.520725510238663
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 29.575651326493244
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 28.90717252889317
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 3818.3601221832914
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 29.575651326493244
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 39.22909411333968
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 26.047220112872257
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 16052.514902391069
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.has_plan
  value: 1.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.acquisition_deg_days
  value: 3628.6636677741535
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 13.968393346342054
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.final_error_max_deg
  value: 3.4691765904426575e-06
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.final_error_rms_deg
  value: 1.8478125578061158e-06
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.time_to_target_days
  value: 25.4375
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 21836.47506470609
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.target_deg
  value: 20.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.tolerance_deg
  value: 0.5
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.utility_ratio
  value: 0.7351239087272133
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.window_days
  value: 60.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.duration_days
  value: 60.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_raan_spread_deg
  value: 0.3625409854622035
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 47.35149558540434
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 29.464454079337884
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 38.363787074165884
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 59.22909411328146
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.max_altitude_drop_km
  value: 29.575651326493244
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
