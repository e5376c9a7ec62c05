# Drum of sample_liggghts.dump: axis along the dump's x, glass panel at +x, gravity along -z.
drum:
  diameter_m: 0.1
  depth_m: 0.012
  axis: x
  front: "+"
  up: "+z"
  centre: [0.1, 0.2, 0.3]
timestep_s: 1.0e-5
classes:
  - {type: 1, name: small, diameter_m: 0.002, material: CA}
  - {type: 2, name: large, diameter_m: 0.003, material: CA}
index_class: small
