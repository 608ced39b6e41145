format: prompted-explore/scene-v1
name: low_007
occlusion: low
blocks:
- name: target
  size:
  - 0.05372
  - 0.05372
  - 0.05039
  position:
  - 0.66268
  - -0.05336
  yaw: 0.74809
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.0462
  - 0.03558
  - 0.05449
  position:
  - 0.66523
  - 0.02818
  yaw: 2.18171
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03505
  - 0.06542
  - 0.05358
  position:
  - 0.57453
  - -0.12126
  yaw: 0.74031
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04521
  - 0.05033
  - 0.05623
  position:
  - 0.65146
  - 0.14635
  yaw: -1.64241
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
