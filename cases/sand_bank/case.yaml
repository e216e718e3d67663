# A sand bank with a free face, for the static strength of the sand through the whole
# pipeline: a dry cohesionless slope stands while its face is flatter than phi and must fail
# where it is steeper (the infinite slope's factor of safety tan(phi)/tan(beta), e.g. Craig's
# Soil Mechanics, section on slopes in cohesionless soil). The bank is the half of an
# embankment (a mirror at its crest's middle, x = 0) and a plane-strain slab (mirrors across
# y), on a rough level floor. The face angle is the geometry's parameter `slope`; the case
# test runs it at 28 deg (must stand) and 34 deg (must fail). README: what it shows.
name: sand_bank
units: explicit          # every quantity below carries its unit
dp: 10 mm                # ten particles up the 0.10 m crest

material:
  name: sand
  rho: 2600 kg/m^3       # the column-collapse sand of the seed study (SPEC section 4), so
  E: 5 MPa               # that the bank's strength is the columns' (docs/accuracy.md)
  nu: 0.3
  phi: 30 deg
  cohesion: 0 Pa
  model: mohr_coulomb

stiffness:
  model: mach            # the project's default: P-wave ten times the free-fall speed

density:
  model: continuity
  lift_on_tension: true
  diffusion: 0.1

boundary:
  model: coulomb

kernel:
  name: cubic_spline
  h_over_dp: 1.2

viscosity:
  alpha: 0.1
  beta: 0

time:
  integrator: predictor_corrector
  cfl: 0.2
  end: 0.6 s             # a failing face has stopped by 0.55 s at dp 10 mm (README)
  output_interval: 0.05 s

gravity: 0 0 -9.81 m/s^2

fills:
  - name: bank
    shape: mesh
    file: ../../geometry/sand_bank/bank.geo
    geo_parameters: {slope: 28 deg, height: 0.10 m, crest: 0.05 m, width: 0.10 m}
    # geostatic start about a level top (K0 = nu/(1 - nu)): the face starts out of balance
    # near it and settles elastically where it can stand

symmetry:
  - {keep: +x, at: 0 m}          # the middle of the crest: the whole bank is twice this
  - {keep: +y, at: -0.05 m}      # the two mirrors across make it plane strain
  - {keep: -y, at: 0.05 m}

walls:
  - name: floor
    shape: floor
    level: 0 m
    center: 0 0 0 m
    radius: 0.6 m
    friction_angle: 30 deg       # a rough floor (delta = phi): failure, if any, in the sand

post:
  kind: generic                  # centre of mass drop, spread, rest
