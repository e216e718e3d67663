# The stability map's stiffness axis (issue 18): the a = 0.9 column at dp 20 mm to 1.0 s over
# time.cfl, the integrator and the reduced stiffness (stiffness.mach 0.05, 0.1 the case's, 0.2:
# E four times, as given, a quarter), 30 runs, classified by scripts/stability_map
# (docs/speed.md, "The stability map").
#
#   build/bin/sphstudy run studies/stability_stiffness_a09.yaml -o runs/studies/stability_stiffness_a09 -j 2 --threads 1
#   /usr/bin/python3 scripts/stability_map runs/studies/stability_stiffness_a09 -o docs/studies/stability_stiffness_a09
name: stability_stiffness_a09
base: ../cases/column_collapse_a0.9/case.yaml
set:
  dp: 20 mm
  guards.action: stop
parameters:
  cfl:
    key: time.cfl
    values: [0.2, 0.4, 0.6, 0.8, 1.0]
  integrator:
    key: time.integrator
    values: [predictor_corrector, leapfrog]
  mach:
    key: stiffness.mach
    values: [0.05, 0.1, 0.2]
keep_frames: false
