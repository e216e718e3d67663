# The levers that skip work on a still deposit, on the speed chart of issue 18: the a = 0.9
# column over dp, the integrator, time.stop_at_rest (the run ends when the deposit is at
# rest) and time.sleep_speed (sleeping sand: 0 off, 5 mm/s), 24 runs, each scored against
# Lube et al. (2004) and timed (times.csv). Whole scenes (symmetry planes are a factor on
# every point: docs/speed.md).
#
#   build/bin/sphstudy run studies/speed_levers_a09.yaml -o runs/studies/speed_levers_a09 -j 2 --threads 1
#   /usr/bin/python3 scripts/speed_chart runs/studies/speed_levers_a09 -o docs/studies/speed_levers_a09
name: speed_levers_a09
base: ../cases/column_collapse_a0.9/case.yaml
parameters:
  dp:
    key: dp
    values: [20 mm, 15 mm, 10 mm]
  integrator:
    key: time.integrator
    values: [predictor_corrector, leapfrog]
  stop_at_rest:
    key: time.stop_at_rest
    values: [false, true]
  sleep:
    key: time.sleep_speed
    values: [0 m/s, 5 mm/s]
keep_frames: false
