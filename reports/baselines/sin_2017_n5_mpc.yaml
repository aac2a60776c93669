# Baseline of scenario 'sin_2017_n5_mpc' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 7.627444140443004
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat1
  value: 7.634156337086097
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat2
  value: 7.613508954619647
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat3
  value: 7.605230349634439
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat4
  value: 7.605038575880826
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 6582.326990000377
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 7.634156337086097
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 17.969208357448224
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 9.0054365138337
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.utility_deg_days
  value: 219537.64974365328
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.has_plan
  value: 1.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.acquisition_deg_days
  value: 7150.895743432909
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.altitude_spent_km
  value: 8.12260677235281
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.final_error_max_deg
  value: 0.1000000000349246
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.final_error_rms_deg
  value: 0.08388490179466021
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.time_to_target_days
  value: 70.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.utility_deg_days
  value: 258480.0613618176
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.target_deg
  value: 72.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.tolerance_deg
  value: 0.5
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.utility_ratio
  value: 0.8493407521918948
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.window_days
  value: 71.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.duration_days
  value: 71.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_raan_spread_deg
  value: 0.003799252736654931
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 66.89873990276828
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 67.61950807628455
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 66.92954230384203
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 68.58300135959871
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.max_altitude_drop_km
  value: 7.634156337086097
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 2.146527809123654
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 2.254198406370051
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 2.3477960230857207
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 2.432825141318972
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 2.485080671792275
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 0.33462923112834697
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 2.485080671792275
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 215.7585738718044
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 107.88693914656774
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 235180.1254600385
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.has_plan
  value: 1.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.acquisition_deg_days
  value: 7150.895743432909
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 8.12260677235281
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.final_error_max_deg
  value: 0.1000000000349246
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.final_error_rms_deg
  value: 0.08388490179466021
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.time_to_target_days
  value: 70.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 258480.0613618176
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.target_deg
  value: 72.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.tolerance_deg
  value: 0.5
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.utility_ratio
  value: 0.9098578985975861
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.window_days
  value: 71.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.duration_days
  value: 71.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_raan_spread_deg
  value: 0.001250469444562103
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 15.876096954219975
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 18.565290767641272
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 17.946229972178116
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 19.853808434098028
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.max_altitude_drop_km
  value: 2.485080671792275
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
