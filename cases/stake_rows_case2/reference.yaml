# Reference figures of this case, read by tests/case/case_test.py (the one checker of every
# case test; its header gives the format). tests/case/CMakeLists.txt only lists which runs
# are tests.
#
# The seed paper's efficiency for this case is not in our sources (shared/), so Area 1, Area 2
# and the efficiency are this build's own figures: regression bounds, which catch a change
# of the answer and say nothing of its truth. docs/validation.md ("Stake rows") calls the
# physics behind them wrong: under the seed's no_slip walls the deposit never comes to rest
# (it drains at about 15 points of efficiency a second after the front stops), and at dp
# 10 mm the 2 cm stakes are two particles thick, so grains enter them. Those two are
# asserted as known failures (issue 15), beside the lab's stop time.
case: stake_rows_case2
runs:
  ci:
    about: >
      Case 2 as committed at dp 20 mm (170 sand particles; a 2 cm stake is one particle
      across, so this run is a regression net, not a prediction) to 2.0 s, when the sand has
      passed the stakes; the CI case test (label case), 29 s of sphrun on 1 thread.
    scene: slope_flow
    set: [dp=0.02, time.end=2.0]
    checks:
      - quantity: total_sand_mass_kg
        value: 2.04
        tolerance: 1.0e-9
        source: SPEC section 4, 2.04 kg of quartz sand in the starting box (Yellin et al. 2013)
      - quantity: force_source
        equals: pair_reactions
        source: sphpost's force from the frames' wall_force (a pressure estimate can be wrong in sign)
      - quantity: run.wall_crossing_grains
        equals: 0
        source: no grain may cross a wall (the wall-crossing guard, issue 5)
        measured: 0 with Coulomb walls at 24.3 deg, this run (b2f01c9, and with the geometric
          wall normal)
      - quantity: efficiency_percent
        value: 40.6
        tolerance: 6
        source: this build's own figure, regression only
        measured: >
          40.59 % at 2.0 s with the Coulomb wall's geometric normal (docs/accuracy.md; 18.82 %
          on b2f01c9 with the stored normals, when grains caught between the stakes left
          sideways): sphprep cases/stake_rows_case2/case.yaml --set dp=20mm --set
          time.end=2s -o D; sphrun D/scene.h5 -o D/f --threads 1; sphpost D/f -o D/r
        basis: >
          6 points, one grain in Area 1 is 12 g, 0.6 points of the 2.04 kg: ten grains. On
          b2f01c9 the same run with density diffusion 0 gave 15.9 % against 18.8, with alpha
          1 16.5 %, with the lift off 15.3 %, with mach 0.05 10.6 % (docs/accuracy.md): a
          change of model shows.
      - quantity: area1_mass_kg
        value: 0.612
        tolerance: 0.12
        source: this build's own figure, regression only
        measured: 0.612 kg at 2.0 s, the run of efficiency_percent (0.108 on b2f01c9)
        basis: the efficiency's 6 points of the 2.04 kg
      - quantity: area2_mass_kg
        value: 0.216
        tolerance: 0.12
        source: this build's own figure, regression only
        measured: 0.216 kg at 2.0 s, the run of efficiency_percent (0.276 on b2f01c9)
        basis: the efficiency's 6 points of the 2.04 kg
      - quantity: sand_mass_removed_kg
        equals: 0
        source: the catch floor holds what runs off the panel; no sand may leave the domain
        known_failure: >
          0.036 kg (3 grains) left the domain by 2.0 s with the geometric wall normal (0.216 kg,
          18 grains, on b2f01c9, most of them shot sideways from the gaps between the stakes
          above the free-fall speed; docs/accuracy.md). No grain is faster than 3.7 m/s at
          1.0 s now; the three that leave cross the side boards' line downstream of the stakes
          (they leave the domain at x 0.98-1.65 m, |y| 0.84-1.47 m, 1.65-1.95 s).

  coarse:
    about: >
      Case 2 as committed at dp 10 mm (1,384 sand particles, 2 cm stakes two particles wide)
      to the case's own end, 4.0 s, so that a stop as late as the stop-time bound plus the
      rest hold (3.9 + 0.1 s) can be seen; label validation (14 min 10 s of sphrun on 1
      thread of a machine running two other jobs, 6bdf13f), not run by scripts/test.
    scene: slope_flow
    set: []
    checks:
      - quantity: total_sand_mass_kg
        value: 2.04
        tolerance: 1.0e-9
        source: SPEC section 4, 2.04 kg of quartz sand in the starting box (Yellin et al. 2013)
      - quantity: force_source
        equals: pair_reactions
        source: sphpost's force from the frames' wall_force (a pressure estimate can be wrong in sign)
      - quantity: run.wall_crossing_grains
        equals: 0
        source: no grain may cross a wall (the wall-crossing guard, issue 5)
        measured: >
          0 on b2f01c9 with Coulomb walls at 24.3 deg (99 grains on c64642f and 78c90b3 under
          no_slip walls)
      - quantity: efficiency_percent
        value: 42.8
        tolerance: 5
        source: this build's own figure, regression only
        measured: >
          43.21 % at 4.0 s on bbbaaba (the floor under the box starting loaded; 43.21 % at
          3.0 s too: the deposit holds), `ctest --test-dir build -R
          validation.stake_rows_case2.coarse`; 42.77 % at 4.0 s, main 6bdf13f (the Coulomb
          wall's geometric normal): sphprep
          cases/stake_rows_case2/case.yaml -o D; sphrun D/scene.h5 -o D/f --threads 1;
          sphpost D/f -o D/r (32.30 % on b2f01c9 with the stored normals; 46.1 % on c64642f
          under no_slip walls, still draining)
        basis: 5 points, 70 of the 1,384 grains
      - quantity: area1_mass_kg
        value: 0.654
        tolerance: 0.1
        source: this build's own figure, regression only
        measured: 0.6441 kg at 4.0 s on bbbaaba; 0.6545 kg, the 6bdf13f run of efficiency_percent (0.5822 on b2f01c9)
        basis: the efficiency's 5 points of the 2.04 kg
      - quantity: area2_mass_kg
        value: 0.218
        tolerance: 0.1
        source: this build's own figure, regression only
        measured: 0.2373 kg at 4.0 s on bbbaaba; 0.2182 kg, the 6bdf13f run of efficiency_percent (0.0766 on b2f01c9)
        basis: the efficiency's 5 points of the 2.04 kg
      - quantity: sand_mass_removed_kg
        equals: 0
        source: the catch floor holds what runs off the panel; no sand may leave the domain
        known_failure: >
          0.0604 kg (41 grains) left the domain by 4.0 s on 6bdf13f (0.248 kg, 168 grains, on
          b2f01c9 with the stored wall normals; the ci run's note)
      - quantity: at_rest
        equals: true
        source: the lab's deposit stopped (SPEC section 4); sand of phi 32 deg rests on a 20 deg panel
        known_failure: >
          Not at rest at 4.0 s on 6bdf13f: 99th-percentile speed 1.29 m/s (1.66 m/s on
          b2f01c9; grains still in flight or sliding on the catch floor).
      - quantity: stop_time_s
        value: 3.0
        tolerance: 0.9
        source: SPEC section 4, the lab's front stopped at about 3.0 s (Yellin et al. 2013 in Abdelrazek et al. 2016)
        basis: >
          "About 3.0 s" with no stated uncertainty, read off a time series: we allow 30 %. The
          run lasts to 4.0 s, past the bound and the hold, so the check fails both ways.
        known_failure: null at 4.0 s, the sand not at rest (above)
