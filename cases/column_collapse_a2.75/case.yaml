# Axisymmetric collapse of a sand column (Lube et al. 2004), the tall column of the seed
# study (Abdelrazek, Kimura & Shimizu 2016). R_i = 0.1 m, a = H_i / R_i = 2.75.
# Same material and settings as cases/column_collapse_a0.9; only the height, the floor's
# radius, the end time and dp differ.
name: column_collapse_a2.75
units: explicit          # every quantity below carries its unit
dp: 10 mm                # our choice (sphprep estimates 2.7 min on one idle thread); the seed's is
                         # 5 mm (69,025 sand particles): --set dp=0.005, estimated 39 min

material:
  name: sand
  rho: 2600 kg/m^3
  E: 5 MPa
  nu: 0.3
  phi: 30 deg
  cohesion: 0 Pa
  model: mohr_coulomb   # the hexagonal pyramid on the principal stresses: exact in triaxial
                        # compression (Ka) and on the plane of failure in shear

stiffness:
  model: mach            # E lowered (never raised) so that the P-wave speed is 10 times the
                         # free-fall speed over the scene's drop (sphprep prints K, G, nu, K0)

density:
  model: continuity      # integrated: no free-surface deficit, so thin flows keep their pressure
  lift_on_tension: true  # a tension cut resets the density to the apex's (Bui et al. 2008)
  diffusion: 0.1         # Molteni & Colagrossi (2009): damps the odd-even density mode

boundary:
  model: coulomb         # walls push along their normal and resist sliding by Coulomb friction
  friction_angle: 22.8 deg # chosen before running, from a source for the pair of materials:
  # delta from wood, the first of Lube et al. (2004)'s bases (they found the spread the same on
  # wood, baize, Plexiglas and sandpaper): Potyondy (1961), Geotechnique 11(4): delta/phi 0.76
  # for dense dry sand on wood parallel to the grain (0.88 across it), as tabulated in
  # Venkatramaiah, Geotechnical Engineering, Table 16.3; 22.8 = 0.76 phi.

kernel:
  name: cubic_spline
  h_over_dp: 1.2

viscosity:
  alpha: 0.1             # on the bulk wave speed sqrt(K/rho0); soil codes use about 0.1
  beta: 0                # (GeoDualSPHysics, after Feng et al. 2021)

time:
  integrator: predictor_corrector
  cfl: 0.2
  end: 1.0 s             # Lube et al.: motion stops after about 3 sqrt(H_i/g) = 0.50 s
  output_interval: 0.02 s
  stop_at_rest: true     # the run ends at the first frame where the deposit has been at rest for
                         # 0.1 s (sphpost's rule): a still pile is not stepped to time.end

gravity: 0 0 -9.81 m/s^2

fills:
  - name: column
    shape: cylinder
    center: 0 0 0 m       # centre of the base, on the floor
    radius: 0.1 m
    height: 0.275 m       # a = 2.75

walls:
  - name: floor
    shape: floor
    level: 0 m
    center: 0 0 0 m
    radius: 0.5 m         # beyond the expected runout of 0.365 m (by 37 %)

# How sphpost measures this scene: as a column collapse, against Lube et al. (2004). A case
# without this line is not scored against that law (sphpost --help, "report kind").
post:
  kind: column_collapse
