# Scaling family for the flatness target of the performance issue: bench/drum100.yaml (2,734
# beads in a 100 mm x 15 mm drum) with the drum 60 mm deep instead of 15, everything else
# the same: the same cross-section, bead mix, fill, packing and step, so the same contacts per
# bead, and the cost per bead-step then measures how the engine scales with the bead count
# alone (docs/performance.md, "One bed, longer drums").
name: bench-drum100-depth60
include: ../../scenes/paper-materials.yaml
drum:
  generate: {diameter_mm: 100, depth_mm: 60, segments: 128}
classes:
  - {name: small, diameter_mm: 2, material: CA}
  - {name: large, diameter_mm: 3, material: CA}
fill: {ratio: 0.25, packing: 0.6, initial_state: mixed}
settling: {max_time_s: 0.5, min_time_s: 0.2}
rotation: {speed_rpm: 10}
time_step: {rayleigh_fraction: 0.4}
duration: {revolutions: 3}
seed: 1
