# The 113k bed of paper-bidensity-4-0B.yaml at the paper's own 0.4 of Rayleigh, with the
# stability limit on: the step is cut while settling whenever the contact stability bound of
# the present contacts exceeds 1 (docs/performance.md, "Choosing the step from the bound").
# At 0.4 without the limit this bed stops on a 5.3 % overlap at t = 0.405 s.
name: bench-paper-bidensity-4-0B-limit
include: ../scenes/paper-materials.yaml
drum:
  generate: {diameter_mm: 300, depth_mm: 42, segments: 128}
classes:
  - {name: dense, diameter_mm: 2, material: CA, colour: "#e8731c"}
  - {name: light, diameter_mm: 2, material: PP, colour: "#2e9e3f"}
index_class: dense
fill: {counts: {dense: 55884, light: 57381}, initial_state: mixed}
settling: {max_time_s: 1.0, min_time_s: 0.4, gravity_ramp_s: 0.25}
rotation: {speed_rpm: 3}
time_step: {rayleigh_fraction: 0.4, stability_limit: 1.0}
duration: {seconds: 0.2}
output: {timeseries_interval_s: 0.005, snapshot_interval_s: 100, vtk: false}
seed: 1
