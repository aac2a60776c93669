# Baseline of scenario 'li_mason_2014_optimal_linear' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 12.757193271559117
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat1
  value: 12.742544116167664
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat2
  value: 12.711411276691251
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat3
  value: 12.74000780030201
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat4
  value: 12.783801140529249
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 3435.589493912059
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 12.783801140529249
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 1.4873846062109806
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 1.4860913098877757
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.utility_deg_days
  value: 20002.10917406293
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
  value: 3708.403766758315
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.altitude_spent_km
  value: 13.838230635101354
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.final_error_max_deg
  value: 0.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.final_error_rms_deg
  value: 0.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.time_to_target_days
  value: 25.536703120689097
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.utility_deg_days
  value: 21837.678716736333
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.target_deg
  value: 20.0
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
  value: 0.915944841643511
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.window_days
  value: 60.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.duration_days
  value: 60.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_raan_spread_deg
  value: 0.15496760303335577
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 18.51261539378902
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 18.513413414766546
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 18.514438056503423
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 18.51516916946275
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.max_altitude_drop_km
  value: 12.783801140529249
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 29.27651470769615
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 29.15265759992144
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 29.136507782877743
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 28.85027398107104
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 28.56409554383663
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 840.9370558725266
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 29.27651470769615
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 27.063007399381604
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 23.91362712861835
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 13058.044755155634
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
  value: 3708.403766758315
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 13.838230635101354
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.final_error_max_deg
  value: 0.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.final_error_rms_deg
  value: 0.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.time_to_target_days
  value: 25.536703120689097
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 21837.678716736333
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.target_deg
  value: 20.0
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
  value: 0.5979593767513388
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.window_days
  value: 60.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.duration_days
  value: 60.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_raan_spread_deg
  value: 0.3628328201122599
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 42.0345911491313
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 41.81037372263381
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 44.36850982840406
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 47.063007399381604
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.max_altitude_drop_km
  value: 29.27651470769615
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
