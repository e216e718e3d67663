# Plane-strain collapse of a block of aluminium bars (Bui et al. 2008, Int. J. Numer. Anal.
# Meth. Geomech. 32, as cited in ../../../shared/REFERENCE.md): a block 0.2 m long and 0.1 m
# high (a = 0.5) against a wall, released at t = 0. For a < 0.65 the back of the block keeps
# its full height (Nguyen, Bui et al., rod experiments). Run as a slab three particles wide
# between two facing mirror planes (plane strain: no flow and no shear across them) with the
# wall at x = 0 a third mirror (frictionless; the sources do not give its friction).
name: bar_collapse_bui2008
units: explicit
dp: 5 mm                 # our choice: 40 x 20 particles in the block's section

material:
  name: aluminium bars
  rho: 2650 kg/m^3
  E: 0.84 MPa
  nu: 0.3
  phi: 19.8 deg
  cohesion: 0 Pa
  model: mohr_coulomb

stiffness:
  model: elastic         # E as given: the P-wave speed 20.7 m/s, 15 times the 1.4 m/s of a
                         # fall through the block's height

density:
  model: continuity
  lift_on_tension: true
  diffusion: 0.1

boundary:
  model: coulomb
  friction_angle: 19.8 deg # the base: delta = phi, our assumption (a base rough to the bars;
                           # the sources give no base friction)

kernel:
  name: cubic_spline
  h_over_dp: 1.2

viscosity:
  alpha: 0.1
  beta: 0

time:
  integrator: predictor_corrector
  cfl: 0.2
  end: 1.0 s             # motion stops after about 3 (H/g)^(1/2) = 0.3 s
  output_interval: 0.02 s
  stop_at_rest: true

gravity: 0 0 -9.81 m/s^2

symmetry:
  - {keep: +x, at: 0 m}        # the wall behind the block (a frictionless mirror)
  - {keep: +y, at: 0 m}        # the slab's two faces: plane strain
  - {keep: -y, at: 15 mm}

fills:
  - name: block
    shape: box
    min: -0.2 -0.1 0 m         # mirrored across x = 0 and wider than the slab across y:
    max: 0.2 0.115 0.1 m       # sphprep keeps x 0 to 0.2 m, y 0 to 15 mm

walls:
  - name: floor          # an open box's bottom (its end walls at x = -0.6 and 0.6 m, beyond the
    shape: open_box      # runout): a rectangle, the same along y, as plane strain needs (a
    min: -0.6 -0.3 0 m   # floor disc's rim would not mirror itself across the slab's faces)
    max: 0.6 0.3 0.3 m

post:
  kind: slope_flow
  flow_direction: 1 0 0
  origin: 0 0 0 m
  sections: [{name: back, at: 0.01 m}]
