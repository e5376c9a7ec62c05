include: [paper-materials.yaml]
drum:
  mesh: {shell: shell.stl, front: front.stl, rear: rear.stl, units: mm}
  materials: {shell: steel, front: glass, rear: steel}
classes:
  - {name: small, diameter_mm: 2, material: CA}
fill: {ratio: 0.2, packing: 0.6, volume_shares: {small: 1}}
rotation: {speed_rpm: 15}
duration: {revolutions: 1}
