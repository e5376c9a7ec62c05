# A mini of the paper's bi-size 1/8 0B bed for quick diagnosis runs: the paper's 42 mm depth,
# panels, materials, bead sizes, fill ratio and speed, in a 150 mm drum (about 8,600 beads).
# The rear-glass twin (paper8-0B-mini-rear-glass.yaml) differs only in the rear panel's material;
# docs/physics-checks.md, "Against the paper", compares the two.
#   tumble run bench/mini/paper8-0B-mini.yaml bench/mini/paper8-0B-mini-rear-glass.yaml --out runs/mini --jobs 2
name: paper8-0B-mini
include: ../../scenes/paper-materials.yaml
drum:
  generate: {diameter_mm: 150, depth_mm: 42, segments: 128}
  materials: {shell: steel, front: glass, rear: steel}
classes:
  - {name: small, diameter_mm: 2, material: CA, colour: "#e8731c"}
  - {name: large, diameter_mm: 3, material: CA, colour: "#1c1c1c"}
index_class: small
fill: {ratio: 0.125, packing: 0.6, initial_state: mixed}
settling: {max_time_s: 0.6, min_time_s: 0.3}
rotation: {speed_rpm: 3}
time_step: {rayleigh_fraction: 0.4}
duration: {seconds: 40}
output: {snapshot_interval_s: 5.0, timeseries_interval_s: 0.5, vtk: false, contacts: false}
seed: 1
skin_per_bead: {min_mm: 0.08, max_mm: 0.8, lookahead_ms: 3}
