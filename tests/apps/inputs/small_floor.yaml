# The tiny column on a floor barely wider than it, in a domain that ends 0.1 m below the
# floor (tests/apps/guards.sh): sand runs off the floor's edge and leaves the domain, which
# stops the run (exit code 11) or, with guards.action: warn, removes the grains.
name: small_floor
units: SI
dp: 0.02
material:
  rho: 2600
  E: 5e6
  nu: 0.3
  phi: 30
time:
  end: 0.3
  output_interval: 0.05
fills:
  - shape: box
    min: [0, 0, 0]
    max: [0.1, 0.1, 0.1]
walls:
  - shape: floor
    level: 0
    center: [0.05, 0.05, 0]
    radius: 0.075
domain:
  min: [-0.15, -0.15, -0.1]
  max: [0.25, 0.25, 0.2]
