# The paper's largest bed: bi-density 1/4 (Table 1: 55,884 CA and 57,381 PP beads of 2 mm,
# 113,265 in all) in the 300 mm x 42 mm drum without baffles, 3 rpm. For cost-per-bead-step
# flatness and memory per bead at 113,000 beads (docs/performance.md).
name: bench-paper-bidensity-4-0B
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
# Half the paper's 0.4 of Rayleigh: at 0.4 this bed, twice as deep as the 1/8 beds, is beyond
# the stability bound of its stiffest contacts (about 1.6 in the settled bed, where 1 is the
# guaranteed limit): the bottom beads jitter and spin, the kinetic energy stays at 1.6e-5 J
# instead of decaying, and settling stops on a 5.3 % overlap at t = 0.405 s. At 0.2 it
# settles cleanly (docs/performance.md, "The 113k bed").
time_step: {rayleigh_fraction: 0.2}
duration: {seconds: 120}
seed: 1
