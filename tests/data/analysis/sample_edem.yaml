# Drum and column mapping of sample_edem.csv (EDEM export in mm, glass panel at -z).
drum:
  diameter_m: 0.1
  depth_m: 0.012
  axis: z
  front: "-"
  up: "+y"
length_unit_m: 0.001
classes:
  - {type: CA2, name: small, diameter_m: 0.002, material: CA}
  - {type: CA3, name: large, diameter_m: 0.003, material: CA}
index_class: small
edem:
  header_line: 2
  columns:
    time: "Time (s)"
    id: "Particle ID"
    type: "Particle Type"
    radius: ~
    diameter: "Diameter (mm)"
    x: "Pos X (mm)"
    y: "Pos Y (mm)"
    z: "Pos Z (mm)"
    vx: ~
    vy: ~
    vz: ~
    wx: ~
    wy: ~
    wz: ~
