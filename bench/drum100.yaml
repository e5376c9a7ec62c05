# Benchmark scene (a) of the performance issue: drum 100 mm x 15 mm, 128-segment shell, fill
# 1/4 at packing 0.6 (625 CA beads of 3 mm and 2,109 of 2 mm, half and half by volume), no
# baffles, 10 rpm, the paper's Tables 2 and 3, time step 0.4 of Rayleigh (4.77e-5 s).
name: bench-drum100
include: ../scenes/paper-materials.yaml
drum:
  generate: {diameter_mm: 100, depth_mm: 15, segments: 128}
classes:
  - {name: small, diameter_mm: 2, material: CA}
  - {name: large, diameter_mm: 3, material: CA}
fill: {ratio: 0.25, packing: 0.6, initial_state: mixed}
settling: {max_time_s: 0.5, min_time_s: 0.2}
rotation: {speed_rpm: 10}
time_step: {rayleigh_fraction: 0.4}
duration: {revolutions: 3}
seed: 1
