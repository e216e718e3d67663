# Reference figures of this case, each with its tolerance, its source and the basis of the
# tolerance, read by tests/case/case_test.py (its header gives the format).
#
# Bui et al. (2008) and the rod experiments of Nguyen, Bui et al., as quoted in
# ../../../shared/REFERENCE.md: for a < 0.65 the back of the block keeps its full height. The
# sources we hold give no runout figure, so the runout is not checked (reported in README).
case: bar_collapse_bui2008
runs:
  ci:
    about: >
      the case as committed (dp 5 mm, a slab 3 dp wide: 2,400 sand particles; plane strain by
      two facing mirror planes, the back wall a third); the CI case test (label case), 84 s
      of sphrun on one thread by sphprep's estimate, 5 min 35 s on a machine shared with two
      other runs (ends at rest at 0.78 s).
    scene: slope_flow
    set: []
    checks:
      - quantity: deposit_max_height_m
        value: 0.1
        tolerance: 0.005
        source: REFERENCE.md (Bui et al. 2008; Nguyen, Bui et al. rod experiments) - for a < 0.65 the back of the block keeps its full height, 0.1 m
        basis: >
          the height map's top is read to a particle layer's half (dp/2 = 2.5 mm) and the
          block starts dp/2 below its nominal top at the lattice's (i + 1/2) dp sites: a
          tolerance of one dp, 5 % of the height
        measured: >
          0.0997 m (-0.3 %) on ac05971 with this case (sphprep/sphrun/sphpost as in README):
          the back stands; the front runs to 0.394 m from the wall (runout_m), at rest from
          0.66 s
      - quantity: sections[*].max_height_m
        value: 0.1
        tolerance: 0.005
        source: REFERENCE.md, as above (the section 'back', 1 cm from the wall)
        basis: as above
      - quantity: at_rest
        equals: true
        source: the rods come to rest (REFERENCE.md's final geometry)
        basis: sphpost's rest rule (the 99th-percentile speed below 5 mm/s for 0.1 s)
