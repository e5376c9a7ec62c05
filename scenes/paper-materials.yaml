# The paper's materials (Mesnier et al., Table 2) and static friction (Table 3), with its
# restitution and rolling friction for every pair. Include it from a scene:
#   include: paper-materials.yaml
# Young's moduli of the beads are reduced on purpose (2.8 MPa), as in the paper, for speed.
materials:
  CA:    {density_kg_m3: 1280, youngs_modulus_pa: 2.8e6,  poisson_ratio: 0.4,  shear_modulus_pa: 1.0e6}
  PP:    {density_kg_m3: 910,  youngs_modulus_pa: 2.84e6, poisson_ratio: 0.42, shear_modulus_pa: 1.0e6}
  steel: {density_kg_m3: 7800, youngs_modulus_pa: 182e9,  poisson_ratio: 0.3}
  glass: {density_kg_m3: 2500, youngs_modulus_pa: 94.3e9, poisson_ratio: 0.21}
pairs:
  - {materials: [CA, CA],    friction: 0.3, restitution: 0.3, rolling_friction: 0.01}
  - {materials: [CA, PP],    friction: 0.6, restitution: 0.3, rolling_friction: 0.01}
  - {materials: [PP, PP],    friction: 0.6, restitution: 0.3, rolling_friction: 0.01}
  - {materials: [CA, steel], friction: 0.3, restitution: 0.3, rolling_friction: 0.01}
  - {materials: [PP, steel], friction: 0.3, restitution: 0.3, rolling_friction: 0.01}
  - {materials: [CA, glass], friction: 0.2, restitution: 0.3, rolling_friction: 0.01}
  - {materials: [PP, glass], friction: 0.2, restitution: 0.3, rolling_friction: 0.01}
contact:
  rolling: constant_directional_torque
