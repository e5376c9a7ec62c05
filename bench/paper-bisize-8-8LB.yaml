# Benchmark scene (c): the paper's bi-size 1/8 bed (Table 1: 8,183 CA beads of 3 mm and
# 27,905 of 2 mm, 36,088 in all) in the 300 mm x 42 mm drum with 8 baffles of 40 mm (8LB), 3 rpm.
name: bench-paper-bisize-8-8LB
include: ../scenes/paper-materials.yaml
drum:
  generate: {diameter_mm: 300, depth_mm: 42, segments: 128, baffles: 8, baffle_height_mm: 40, baffle_thickness_mm: 2}
classes:
  - {name: small, diameter_mm: 2, material: CA}
  - {name: large, diameter_mm: 3, material: CA}
fill: {counts: {small: 27905, large: 8183}, initial_state: mixed}
settling: {max_time_s: 0.6, min_time_s: 0.3}
rotation: {speed_rpm: 3}
time_step: {rayleigh_fraction: 0.4}
duration: {seconds: 120}
seed: 1
# Per-bead skins (engine/BeadSkins.hpp), as the 0B bed: the same contacts as any skin, with 3.9
# times fewer list builds than one 0.3 mm skin on the flowing bed (12.44 against 9.25 M
# particle-steps/s on 2 threads, 20 December; docs/performance.md, "Wall contacts on lanes").
skin_per_bead: {min_mm: 0.08, max_mm: 0.8, lookahead_ms: 3}
