name: hcp_hopper
units: SI
dp: 0.01
packing: hcp
material: {rho: 1500, E: 5e6, nu: 0.3, phi: 30}
gravity: 0 -4 -9
time: {end: 0.01, output_interval: 0.01}
fills:
  - {name: hopper, shape: cylinder, center: 0 0 0.05 m, radius: 0.05 m, height: 0.1 m, level: 0.04 m, mass: 0.5 kg}
  - {shape: box, min: 0.1 0 0 m, max: 0.15 0.05 0.05 m, packing: cubic}
walls:
  - {shape: floor, level: 0 m, center: 0 0 0 m, radius: 0.3 m, layers: 3}
  - {shape: cylinder, center: 0.2 0 0 m, radius: 0.02 m, height: 0.05 m}
  - {shape: open_box, min: -0.1 -0.1 0 m, max: 0.25 0.1 0.1 m, layers: 2}
max_particles: 1e6
