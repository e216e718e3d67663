# Reference figures of this case, read by tests/case/case_test.py (its header gives the
# format). The closed form: a dry cohesionless layer on a slope theta is stable on every
# plane parallel to the slope while tan(theta) < tan(phi) (the infinite slope; Craig's Soil
# Mechanics, section on infinite slopes): here the factor of safety is 1.59.
case: infinite_slope_20
runs:
  coarse:
    about: >
      dp 10 mm (6,000 sand particles, the 20 cm layer a plane-strain slab between two
      mirrors), the case as committed to 1.0 s; label validation (about 3.5 min on one
      thread), not in CI.
    scene: slope_flow
    set: []
    checks:
      - quantity: upslope_mass_kg
        at_least: 6.18
        source: >
          the infinite slope, factor of safety tan(phi)/tan(theta) = 1.59: the 20 x 20 x 6
          particles of 2.6 g upslope of x = -0.05 m (6.24 kg) stay there
        basis: >
          1 % of 6.24 kg over 1.0 s (issue 15's "< 1 % mass change over 1 s" for a deposit at
          rest); the region reaches 20 cm beyond the upper end, so what falls off that end's
          face stays in it, and ends 30 cm (five layer depths) above the lower end's face,
          whose collapse is local. A line of 20 particles across the slab is 0.83 %
        measured: >
          6.188 kg (-0.83 %: one line of particles crossed x = -0.05 m by 0.5 s, none after;
          2026-12-25 with this case on e0dd2d6, 199 s on one thread beside another job, and
          again on aef0d28, whose walls behind the mirrors start loaded). With the
          strip's sides free (before the mirrors) 5.476 kg, -12.2 %: the side faces
          collapsed and drew the whole strip into its active state (README)
      - quantity: at_rest
        equals: true
        source: the same closed form; the two end faces collapse to a slope below phi and stop
        basis: sphpost's rest rule (the 99th-percentile speed below 5 mm/s for 0.1 s)
        measured: at rest (kinetic energy 0.118 J at 0.2 s, 1.9e-5 J from 0.9 s)
      - quantity: sand_mass_removed_kg
        equals: 0
        source: the floor (radius 0.6 m) is wider than the layer and any runout here
