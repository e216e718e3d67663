# A sand layer on a 20 deg slope, 30 deg of internal friction: the infinite-slope check of
# the deposit at rest (issue 15: "deposits creep on a 20 deg panel"). For a dry cohesionless
# layer parallel to a slope the factor of safety against sliding on any plane parallel to it
# is tan(phi)/tan(theta) = 0.577/0.364 = 1.59 (e.g. Craig's Soil Mechanics, infinite slopes;
# a textbook closed form, not in REFERENCE.md): away from its two ends the layer must stay.
# The floor is horizontal and gravity is tilted by 20 deg towards +x, so x is downslope and z
# is normal to the slope.
name: infinite_slope_20
units: explicit          # every quantity below carries its unit
dp: 10 mm                # six particles through the layer

material:
  name: sand
  rho: 2600 kg/m^3       # the column-collapse sand of the seed study (SPEC section 4)
  E: 5 MPa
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
  end: 1.0 s
  output_interval: 0.02 s

gravity: 3.355186 0 -9.218449 m/s^2   # 9.81 m/s^2 at 20 deg from the slope's normal

fills:
  - name: layer
    shape: box
    min: -0.25 -0.10 0 m
    max: 0.25 0.10 0.06 m
    surface_normal: 0 0 1  # the slope's normal: the layer starts in the infinite slope's
                           # equilibrium, sigma n = rho0 d g (README "fills")
    k0: 1                  # along the layer over normal: inside the yield surface, which at
                           # 20 deg and phi 30 deg admits 0.632 to 2.70 (sphprep prints it);
                           # the elastic default nu/(1 - nu) = 0.43 lies beyond. Chosen for
                           # that, before running; 0.43 gave the same upslope mass (README)

# The slope is infinite across too: its two sides (y = -0.1 and 0.1 m) are mirrors, so the
# 20 cm layer is a plane-strain slab of itself. With free sides the 6 cm side faces collapse
# and draw the whole 20 cm strip out sideways into its active state (README, "What it gives").
symmetry:
  - {keep: +y, at: -0.10 m}
  - {keep: -y, at: 0.10 m}

walls:
  - name: floor
    shape: floor
    level: 0 m
    center: 0 0 0 m
    radius: 0.6 m
    friction_angle: 28 deg   # above the slope's 20 deg so that the base holds (a rough base,
                             # below phi so that failure, if any, is inside the sand)

post:
  kind: slope_flow

# The upslope part of the layer, from its upper end (and what falls off that end) to 5 cm
# above the middle: 30 cm of layer away from the downslope end, whose 6 cm face collapses.
# Its sand mass at the last frame is the check of reference.yaml.
regions:
  - name: upslope
    min: -0.45 -0.30 -0.05 m
    max: -0.05 0.30 0.20 m
