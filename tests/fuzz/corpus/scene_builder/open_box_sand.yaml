# The soak scene of scripts/soak (issue 5): an 8 x 8 x 4 cm block of sand, 256 particles at
# dp = 10 mm, released in a 16 x 16 cm open box with 3 cm high sides (3 staggered layers of
# wall particles), where it slumps against the sides and comes to rest. end is far beyond any
# soak: scripts/soak stops the run with --max-steps.
name: soak_sand_box
units: SI
dp: 0.01
material:
  rho: 2600
  E: 5e6
  nu: 0.3
  phi: 30
time:
  end: 100000
  output_interval: 2
fills:
  - name: sand
    shape: box
    min: [0, 0, 0]
    max: [0.08, 0.08, 0.04]
walls:
  - name: box
    shape: open_box
    min: [-0.04, -0.04, 0]
    max: [0.12, 0.12, 0.03]
