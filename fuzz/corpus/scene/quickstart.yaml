# Quickstart: a small bi-size drum (100 mm x 15 mm, no baffles) with 2 mm and 3 mm CA beads,
# 1/8 fill, randomly mixed, two revolutions at 15 rpm. A few minutes on 2 cores.
name: quickstart
include: paper-materials.yaml
drum:
  generate: {diameter_mm: 100, depth_mm: 15, segments: 128}
  materials: {shell: steel, front: glass, rear: steel}
classes:
  - {name: small, diameter_mm: 2, material: CA, colour: "#e8731c"}
  - {name: large, diameter_mm: 3, material: CA, colour: "#1c1c1c"}
index_class: small
fill: {ratio: 0.125, packing: 0.6, initial_state: mixed}
settling: {max_time_s: 0.6, min_time_s: 0.2, kinetic_energy_per_bead_j: 1.0e-9}
rotation: {speed_rpm: 15, ramp_s: 0.2}
time_step: {rayleigh_fraction: 0.4}
duration: {revolutions: 2}
output: {snapshot_interval_s: 1.0, timeseries_interval_s: 0.05}
seed: 1
