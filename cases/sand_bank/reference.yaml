# Reference figures of this case, read by tests/case/case_test.py (its header gives the
# format). The closed form: a dry cohesionless slope of face angle beta stands while
# tan(beta) < tan(phi) and fails where it is steeper (the factor of safety of a cohesionless
# face, tan(phi)/tan(beta); Craig's Soil Mechanics, slopes in cohesionless soil). phi 30 deg:
# the 28 deg face (factor 1.09) must stand, the 34 deg face (0.86) must fail. Together they
# put the sand's static friction through the pipeline between 28 and 34 deg: a yield surface
# stronger in shear than Mohr-Coulomb's (the seed's cone, m = tan phi: 34.7 deg in shear at
# phi 30) holds the 34 deg face (README), a weaker one lets the 28 deg face slump.
case: sand_bank
runs:
  holds_28:
    about: >
      the case as committed, the face at 28 deg (1,440 sand particles of the half slab, dp
      10 mm) to 0.6 s; label case (CI), about 40 s on one thread.
    scene: generic
    set: ["fills.bank.geo_parameters.slope=28 deg"]
    checks:
      - quantity: centre_of_mass_drop_m
        at_most: 0.001
        source: >
          the cohesionless face at 28 deg, factor of safety tan(30)/tan(28) = 1.09: it stands
        basis: >
          elastic settlement under the bank's own weight, about rho g H / K over the height
          (2600 x 9.81 x 0.1 / 2.5e5 Pa, 1 %), lowers the centre of mass by a few tenths of a
          millimetre; a face that flattens by 5 deg (to the 23 deg a collapsing 40 deg face
          settles at, README) lowers it by about 2.1 mm (the wedge turned about the face's
          middle), and a face-layer slide of one dp by about 0.7 mm
        measured: >
          0.37 mm at 0.6 s (0.56 mm at 1.0 s), at rest from 0.10 s; the face stays at 28.6 deg
          (the lattice's staircase, fitted); 2026-12-25 on d1543cc
      - quantity: at_rest
        equals: true
        source: the same closed form
        basis: sphpost's rest rule (the 99th-percentile speed below 5 mm/s for 0.1 s)
        measured: at rest from 0.10 s
  fails_34:
    about: >
      the same bank with its face at 34 deg (1,250 sand particles) to 0.6 s; label case (CI),
      about 40 s on one thread.
    scene: generic
    set: ["fills.bank.geo_parameters.slope=34 deg"]
    checks:
      - quantity: centre_of_mass_drop_m
        at_least: 0.0014
        source: >
          the cohesionless face at 34 deg, factor of safety tan(30)/tan(34) = 0.86: it fails
          and cannot stop steeper than phi
        basis: >
          the least change that leaves it standing: the face turned about its middle from 34
          to 30 deg moves a wedge of 2.8e-4 m^2 (of the half bank's 1.24e-2 m^2 per metre)
          6.3 cm down, lowering the centre of mass by 1.4 mm
        measured: >
          2.72 mm at 0.6 s (2.94 mm at 1.0 s; the face settles at about 28 deg); with the
          seed's cone (`--set material.model=mohr_coulomb_j2`) 0.41 mm: the face stands at
          33.7 deg and this check fails. 2026-12-25 on d1543cc
