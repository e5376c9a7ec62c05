# The paper's bi-size 1/8 run without baffles (Mesnier et al., Table 1 and Table 5): 8,183 CA
# beads of 3 mm and 27,905 of 2 mm (36,088) in the 300 mm x 42 mm slice drum (front glass,
# rear and wall steel), randomly mixed as in the paper's simulations, settled, then 2 minutes
# at 3 rpm (6 revolutions). The paper's EDEM run took 2 days on 20 Xeon cores; Table 5 gives
# GSI 0.181 and FLSI 0.429 after the 2 minutes. The same bed as bench/paper-bisize-8-0B.yaml,
# with output: about 1.3-1.5 hours on 2 cores (docs/physics-checks.md, "Against the paper").
name: paper-bisize-8-0B
include: paper-materials.yaml
drum:
  generate: {diameter_mm: 300, depth_mm: 42, segments: 128}
  materials: {shell: steel, front: glass, rear: steel}
classes:
  - {name: small, diameter_mm: 2, material: CA, colour: "#e8731c"}
  - {name: large, diameter_mm: 3, material: CA, colour: "#1c1c1c"}
index_class: small
fill: {counts: {small: 27905, large: 8183}, initial_state: mixed}
settling: {max_time_s: 0.6, min_time_s: 0.3}
rotation: {speed_rpm: 3}
time_step: {rayleigh_fraction: 0.4}
duration: {seconds: 120}
output: {snapshot_interval_s: 5.0, timeseries_interval_s: 0.5, vtk: false, contacts: false}
seed: 1
skin_per_bead: {min_mm: 0.08, max_mm: 0.8, lookahead_ms: 3}
threads: 2
