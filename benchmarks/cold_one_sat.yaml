# issue #18 item 2, "Cold start": the smallest run a user makes, where JVM start, class loading
# and JIT warm-up weigh most (benchmarks/bench_cold_start.py).
name: cold_one_sat
description: One Dove, 10 days of NRLMSISE-00 at 600 s sampling, default force model.
epoch: "2014-02-11T00:00:00Z"
duration_days: 10
sample_step_s: 600
fleet:
  count: 1
  orbit: {altitude_km: 400, inclination_deg: 51.6}
truth:
  density: {mode: variable, model: nrlmsise00}
execution:
  threads: 1
