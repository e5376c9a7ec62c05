# Soak: the 100 mm benchmark bed (2,734 beads) for 10^6 steps of rotation at 10 rpm
# (47.7 s of rotation at dt = 4.774e-5 s, about 8 revolutions). See bench/soak.sh.
name: soak-drum100
include: ../scenes/paper-materials.yaml
drum:
  generate: {diameter_mm: 100, depth_mm: 15, segments: 128}
classes:
  - {name: small, diameter_mm: 2, material: CA}
  - {name: large, diameter_mm: 3, material: CA}
fill: {ratio: 0.25, packing: 0.6, initial_state: mixed}
settling: {max_time_s: 0.5, min_time_s: 0.2}
rotation: {speed_rpm: 10}
duration: {seconds: 47.74}
output: {snapshot_interval_s: 5.0, timeseries_interval_s: 0.5, vtk: false}
seed: 1
