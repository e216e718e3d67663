# Reference figures of this case, each with its tolerance, its source and the basis of the
# tolerance, read by tests/case/case_test.py (the one checker of every case test; its header
# gives the format). tests/case/CMakeLists.txt only lists which runs are tests.
#
# The laws are Lube, Huppert, Sparks & Hallworth (2004), J. Fluid Mech. 508, as quoted in
# ../../../shared/REFERENCE.md; sphpost compares with them at the R_i and a it measures from
# the first frame (report.json *_reference_m, *_relative_error). "At rest" is sphpost's:
# the 99th-percentile sand speed below the run's rest speed (0.005 m/s, guards.rest_speed's
# default: a grain moves dp/20 in 0.1 s at dp 10 mm) for 0.1 s (libs/post rest.h).
case: column_collapse_a0.9
runs:
  coarse:
    about: >
      dp 10 mm (2,844 sand particles), the case as committed (time.end 1.0 s; with
      time.stop_at_rest it ends at 0.90 s, at rest from 0.780 s); the CI case test (label
      case), 37 s of sphrun on an idle machine.
    scene: column_collapse
    set: [dp=0.01]
    checks:
      - quantity: runout_relative_error
        value: 0
        tolerance: 0.10
        source: Lube et al. 2004, (R_inf - R_i)/R_i = 1.24 a for a < 1.7
        basis: >
          The runout still moves with dp (docs/accuracy.md, on b2f01c9: -3.6 % at 10 mm, +5.1 %
          at 5 mm): 10 % at this dp, where R_i is ten particles; 5 % at the seed's 5 mm (run
          seed_resolution).
      - quantity: deposit_height_relative_error
        value: 0
        tolerance: 0.15
        source: Lube et al. 2004, H_inf/R_i = 0.88 a^(1/6) (a > 0.74), quoted from secondary sources
        basis: >
          The runout's 10 %, plus the height's quantisation to particle layers (dp/2 = 5.6 %
          of H_inf at dp 10 mm); REFERENCE.md asks for a wider tolerance on this branch.
        known_failure: >
          Measured -27.3 % (0.0650 m; main b2f01c9 with the cases of 19c163c, docs/accuracy.md):
          the centre of the column flows outward instead of standing as Lube's cone, at every
          setting tried (yield surface, stiffness, floor friction, density model); -24.3 % at
          dp 5 mm. Cause not found (issue 15).
      - quantity: at_rest
        equals: true
        source: Lube et al. 2004, the deposits come to rest (motion stops after about 3 (H_i/g)^(1/2))
        basis: >
          the rest criterion above; time.stop_at_rest ends the run where it holds, and
          time.end 1.0 s leaves room for it (a run not at rest by then fails this check)
        measured: >
          at rest from 0.780 s, the run ended at 0.90 s (scripts/demo from a fresh clone at
          bbbaaba, the floor starting loaded; 0.680 s and 0.80 s at 5e583db); to 1.0 s without the stop the runout is 8e-7 and the height 7.3e-4 of
          themselves away (docs/speed.md, "A deposit at rest"); with the case's earlier end of
          0.6 s it was not at rest (5.4 mm/s at 0.56 s)
      - quantity: stop_time_relative_error
        value: 0
        tolerance: 0.25
        source: Lube et al. 2004, motion stops after about 3 (H_i/g)^(1/2)
        basis: >
          The prefactor is given to one figure ("about 3": 2.5 to 3.5, +-17 %), and the stop
          is read off frames 0.02 s apart (7 % of the law's 0.287 s).
        known_failure: >
          0.780 s against 0.287 s, +172 %, since the floor starts loaded (bbbaaba's
          scripts/demo; 0.680 s, +137 %, with the geometric wall normal alone; 0.780 s, +172 %,
          before it, docs/speed.md; 0.400 s, +39 %, on c64642f); at
          dp 5 mm 0.420 s (+46 %): a slow tail of small motion after the front stops (by the
          front, 0.28 s, -2.5 %).
      - quantity: sand_mass_removed_kg
        equals: 0
        source: the floor (radius 0.32 m) is wider than any runout; no sand may leave

  seed_resolution:
    about: >
      dp 5 mm (the seed's, 22,752 sand particles) to 0.6 s (or to rest); label validation (42 min on 2
      threads), not run by scripts/test.
    scene: column_collapse
    # time.end 0.6 s: at rest from 0.420 s, sphpost's rest rule needs 0.1 s more than the
    # 0.5 s this run had (at_rest failed at 0.5 s, 2026-12-24); time.stop_at_rest ends it at
    # rest (0.54 s with the leapfrog, docs/speed.md). The 0.6 s run itself not rerun here.
    set: [dp=0.005, time.end=0.6]
    checks:
      - quantity: runout_relative_error
        value: 0
        tolerance: 0.05
        source: Lube et al. 2004, (R_inf - R_i)/R_i = 1.24 a for a < 1.7
        basis: >
          The seed study's resolution; +2.4 % on the earlier physics (docs/validation.md,
          2026-12-13), the change from 7 to 5 mm (+2.5 %) of the same size, so 5 % is what is
          known here.
        known_failure: >
          +5.1 % on b2f01c9 (frames to 0.6 s, 12 min 34 s on 1 thread, docs/accuracy.md): it
          moved +8.7 % from dp 10 mm, not converged.
      - quantity: deposit_height_relative_error
        value: 0
        tolerance: 0.10
        source: Lube et al. 2004, H_inf/R_i = 0.88 a^(1/6) (a > 0.74), quoted from secondary sources
        basis: the runout's 5 % and the layer quantisation (dp/2 = 2.8 % of H_inf)
        known_failure: -24.3 % on b2f01c9 (as the coarse run's height, docs/accuracy.md)
      - quantity: at_rest
        equals: true
        source: Lube et al. 2004, the deposits come to rest
      - quantity: stop_time_relative_error
        value: 0
        tolerance: 0.25
        source: Lube et al. 2004, motion stops after about 3 (H_i/g)^(1/2)
        basis: >
          As the coarse run.
        known_failure: 0.420 s, +46 % on b2f01c9 (docs/accuracy.md)
