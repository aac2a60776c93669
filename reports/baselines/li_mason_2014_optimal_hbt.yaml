# Baseline of scenario 'li_mason_2014_optimal_hbt' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 12.87188865304779
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat1
  value: 12.856477448141959
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat2
  value: 12.825849663679037
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat3
  value: 12.826104221612695
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat4
  value: 12.874496706798709
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 3510.2781124892226
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 12.874496706798709
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 1.4876962034613825
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 1.486244368215
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.utility_deg_days
  value: 20153.257575911022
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
  value: 3659.215814095362
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.altitude_spent_km
  value: 13.952172237981358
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
  value: 30.65253477676675
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.utility_deg_days
  value: 21872.457302118153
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
  value: 0.9213988761088749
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
  value: 0.14219823920393537
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 18.51397843786981
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 18.514170740789268
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 18.514570559142157
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 18.512303796538617
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.max_altitude_drop_km
  value: 12.874496706798709
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 29.532565031909144
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 29.289108088033572
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 29.558814003474254
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 29.495130129649624
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 28.827339619419035
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 3972.946442486547
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 29.558814003474254
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 34.854352000693325
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 26.897907947794618
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 16214.342128966788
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
  value: 3659.215814095362
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 13.952172237981358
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
  value: 30.65253477676675
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 21872.457302118153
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
  value: 0.7413132372372524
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
  value: 0.3659824363263624
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 50.29439087276114
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 23.341279756568838
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 47.39068611257244
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 54.854352000693325
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.max_altitude_drop_km
  value: 29.558814003474254
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
