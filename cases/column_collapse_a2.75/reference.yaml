# Reference figures of this case, read by tests/case/case_test.py (its header gives the
# format); tests/case/CMakeLists.txt lists which runs are tests. Laws: Lube, Huppert, Sparks
# & Hallworth (2004), J. Fluid Mech. 508, as quoted in ../../../shared/REFERENCE.md, at the R_i
# and a sphpost measures from the first frame (a about 2.69 at dp 10 mm). "At rest" as in
# ../column_collapse_a0.9/reference.yaml.
case: column_collapse_a2.75
runs:
  coarse:
    about: >
      dp 10 mm (8,848 sand particles), the case as committed to 1.0 s (or to rest:
      time.stop_at_rest); label validation
      (18 min 42 s on 1 thread, docs/validation.md), not run by scripts/test.
    scene: column_collapse
    checks:
      - quantity: runout_relative_error
        value: 0
        tolerance: 0.10
        source: Lube et al. 2004, (R_inf - R_i)/R_i = 1.6 a^(1/2) for a > 1.7
        basis: as the a = 0.9 case at this dp (R_i is ten particles)
        measured: +6.0 % (2026-12-25, aef0d28, quarter); +8.1 % (2026-12-24)
      - quantity: deposit_height_relative_error
        value: 0
        tolerance: 0.15
        source: Lube et al. 2004, H_inf/R_i = 0.88 a^(1/6) (a > 0.74), quoted from secondary sources
        basis: as the a = 0.9 case at this dp
        measured: >
          -13.9 % (2026-12-25 on aef0d28, as a quarter, which is exact; docs/accuracy.md, "The
          a = 2.75 column at dp 10, 7 and 5 mm"); -14.1 % (2026-12-24, this run, label
          validation); +19.4 % on c64642f before the geometric wall normal, when it was a
          known failure (the deposit too tall)
      - quantity: at_rest
        equals: true
        source: Lube et al. 2004, the deposits come to rest
      - quantity: stop_time_relative_error
        value: 0
        tolerance: 0.25
        source: Lube et al. 2004, motion stops after about 3 (H_i/g)^(1/2)
        basis: one-figure prefactor (+-17 %) and the frame interval (0.02 s, 4 % of 0.50 s)
        known_failure: >
          Measured 0.720 s against 0.507 s, +42 % (main c64642f with rest.h, this run), as the a = 0.9
          column's +39 %.
      - quantity: sand_mass_removed_kg
        equals: 0
        source: the floor is wider than any runout; no sand may leave
