name: inline
materials:
  CA: {density_kg_m3: 1050, youngs_modulus_pa: 1.0e7, poisson_ratio: 0.25}
  steel: {density_kg_m3: 7800, youngs_modulus_pa: 2.0e11, poisson_ratio: 0.3}
  glass: {density_kg_m3: 2500, youngs_modulus_pa: 6.0e10, poisson_ratio: 0.23}
pairs:
  - {materials: [CA, CA], friction: 0.5, restitution: 0.3, rolling_friction: 0.01}
  - {materials: [CA, steel], friction: 0.4, restitution: 0.3}
  - {materials: [CA, glass], friction: 0.2, restitution: 0.3}
contact: {rolling: epsd, epsd_damping_ratio: 0.3, cohesion: sjkr, cohesion_energy_density_j_m3: 1000}
drum:
  generate: {diameter_mm: 80, depth_mm: 12, segments: 16, baffles: 4, baffle_height_mm: 10, baffle_thickness_mm: 2, baffle_first_angle_deg: 45}
classes:
  - {name: a, diameter_mm: 2, diameter_spread: 0.1, material: CA, colour: "#ff0000"}
  - {name: b, diameter_mm: 3, material: CA}
index_class: b
fill: {counts: {a: 100, b: 50}, initial_state: side_by_side, lattice_spacing: 1.1}
settling: {max_time_s: 1, min_time_s: 0.1, kinetic_energy_per_bead_j: 1.0e-9}
rotation: {speed_rpm: -10, ramp_s: 0.5}
time_step: {fixed_s: 1.0e-6, force: false}
duration: {seconds: 3}
output: {snapshot_interval_s: 0.5, timeseries_interval_s: 0.1, vtk: false, contacts: false}
skin_mm: 0.2
seed: 42
threads: 1
