# The stability map's remedies (issue 18): the a = 0.9 column at dp 20 mm to 1.0 s with 5 kPa
# of cohesion (tension, where the artificial stress acts) over time.cfl, the integrator, the
# kernel, the artificial stress (Gray, Monaghan & Swift 2001; epsilon 0, 0.3) and the density
# diffusion (Molteni & Colagrossi 2009; delta 0, 0.1 the case's): 80 runs, classified by
# scripts/stability_map (docs/speed.md, "The stability map").
#
#   build/bin/sphstudy run studies/stability_remedies_a09.yaml -o runs/studies/stability_remedies_a09 -j 2 --threads 1
#   /usr/bin/python3 scripts/stability_map runs/studies/stability_remedies_a09 -o docs/studies/stability_remedies_a09
name: stability_remedies_a09
base: ../cases/column_collapse_a0.9/case.yaml
set:
  dp: 20 mm
  material.cohesion: 5 kPa
  guards.action: stop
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
  artificial_stress:
    key: artificial_stress.epsilon
    values: [0, 0.3]
  diffusion:
    key: density.diffusion
    values: [0, 0.1]
keep_frames: false
