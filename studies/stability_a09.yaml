# Where the method breaks (issue 18's stability map, a first part): the a = 0.9 column at
# dp 20 mm to 1.0 s over time.cfl, the integrator, the kernel, the Poisson ratio (to the
# semolina's 0.49) and cohesion (0, 5 kPa: tension), a full grid of 80 runs. Each run is
# classified by scripts/stability_map from what sphstudy and sphpost recorded: stopped by a
# guard (which), not at rest by the end (the pile rings or creeps), or stable (docs/speed.md).
#
#   build/bin/sphstudy run studies/stability_a09.yaml -o runs/studies/stability_a09 -j 2 --threads 1
#   /usr/bin/python3 scripts/stability_map runs/studies/stability_a09 -o docs/studies/stability_a09
name: stability_a09
base: ../cases/column_collapse_a0.9/case.yaml
set:
  dp: 20 mm
  guards.action: stop     # a guard ends the run: the map records which
parameters:
  cfl:
    key: time.cfl
    values: [0.2, 0.4, 0.6, 0.8, 1.0]
  integrator:
    key: time.integrator
    values: [predictor_corrector, leapfrog]
  kernel:
    key: kernel.name
    values: [cubic_spline, wendland_c2]
  nu:
    key: material.nu
    values: [0.3, 0.49]
  cohesion:
    key: material.cohesion
    values: [0 Pa, 5 kPa]
keep_frames: false
