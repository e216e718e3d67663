# Speed against accuracy on the a = 2.75 column (issue 18's chart): resolution, integrator,
# time step, reduced stiffness and viscosity in a full grid of 32 runs, each scored against
# Lube et al. (2004) (runout_relative_error, deposit_height_relative_error) and timed
# (times.csv). The case's own physics otherwise, stop_at_rest on (a still pile is not
# stepped on). Symmetry planes are left out: they give the same answer to 1e-10 at about
# half the time (docs/speed.md), a factor on every point.
#
#   build/bin/sphstudy run studies/speed_accuracy_a275.yaml -o runs/studies/speed_a275 -j 2 --threads 1
#   /usr/bin/python3 scripts/speed_chart runs/studies/speed_a275 -o docs/studies/speed_accuracy_a275
#
# (docs/speed.md gives the time it took.)
name: speed_accuracy_a275
base: ../cases/column_collapse_a2.75/case.yaml
parameters:
  dp:
    key: dp
    values: [20 mm, 15 mm]       # 10 mm: 16 runs of 1-4 min each, not run
  integrator:
    key: time.integrator
    values: [predictor_corrector, leapfrog]
  cfl:                     # the leapfrog rings from about 0.55, the predictor-corrector 0.8
    key: time.cfl
    values: [0.2, 0.4]
  mach:                    # the reduced stiffness: top speed over P-wave speed
    key: stiffness.mach
    values: [0.1, 0.2]
  alpha:                   # 0 was stable on the a = 0.9 column (docs/accuracy.md, Viscosity)
    key: viscosity.alpha
    values: [0.1, 0]
keep_frames: false
