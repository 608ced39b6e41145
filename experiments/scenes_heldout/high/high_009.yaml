format: prompted-explore/scene-v1
name: high_009
occlusion: high
blocks:
- name: target
  size:
  - 0.05171
  - 0.05171
  - 0.05228
  position:
  - 0.67445
  - 0.06508
  yaw: 0.11796
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03622
  - 0.07478
  - 0.05996
  position:
  - 0.72778
  - 0.06744
  yaw: 0.11796
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03851
  - 0.07999
  - 0.06392
  position:
  - 0.62221
  - 0.06498
  yaw: -3.02363
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.0349
  - 0.06176
  - 0.0604
  position:
  - 0.68211
  - 0.01104
  yaw: -1.45283
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.05473
  - 0.05193
  - 0.05449
  position:
  - 0.59277
  - -0.12594
  yaw: -1.89076
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
