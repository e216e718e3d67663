# The tiny case with one more sand grain inside the floor's layers (tests/apps/guards.sh): it
# sits in a hole of the shifted second layer, right under a first-layer particle, so the
# wall-crossing guard (exit code 14) trips at the first check, step 1.
name: grain_in_floor
units: SI
dp: 0.02
material:
  rho: 2600
  E: 5e6
  nu: 0.3
  phi: 30
time:
  end: 0.02
  output_interval: 0.01
fills:
  - shape: box
    min: [0, 0, 0]
    max: [0.1, 0.1, 0.1]
  - name: grain
    shape: box
    min: [0.045, 0.045, -0.035]
    max: [0.055, 0.055, -0.025]
walls:
  - shape: floor
    level: 0
    center: [0.05, 0.05, 0]
    radius: 0.2
