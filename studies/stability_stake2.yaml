# The stability map on a stake case (issue 18): stake case 2 at dp 15 mm (a 2 cm stake about
# one particle and a half wide) to 4.0 s (the case's end) over time.cfl and the integrator,
# 10 runs, classified by scripts/stability_map with the efficiency as the answer
# (docs/speed.md, "The stability map"). The case's guards warn (guards.action: warn: a few
# grains get behind a stake's particles at this dp, and grains that jump the side walls leave
# the domain and are removed, counted in the log); NaN and a collapsed time step still end a
# run.
#
#   build/bin/sphstudy run studies/stability_stake2.yaml -o runs/studies/stability_stake2 -j 2 --threads 1
#   /usr/bin/python3 scripts/stability_map runs/studies/stability_stake2 -o docs/studies/stability_stake2 --metric efficiency_percent
name: stability_stake2
base: ../cases/stake_rows_case2/case.yaml
set:
  dp: 15 mm
  time.end: 4.0 s
parameters:
  cfl:
    key: time.cfl
    values: [0.2, 0.4, 0.6, 0.8, 1.0]
  integrator:
    key: time.integrator
    values: [predictor_corrector, leapfrog]
keep_frames: false
