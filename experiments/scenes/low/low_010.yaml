format: prompted-explore/scene-v1
name: low_010
occlusion: low
blocks:
- name: target
  size:
  - 0.04968
  - 0.04968
  - 0.04766
  position:
  - 0.64497
  - 0.01246
  yaw: -0.39186
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04147
  - 0.03389
  - 0.05962
  position:
  - 0.57251
  - 0.15112
  yaw: -2.94187
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04516
  - 0.06927
  - 0.05327
  position:
  - 0.68292
  - -0.1449
  yaw: 2.28741
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04562
  - 0.07145
  - 0.04237
  position:
  - 0.65348
  - 0.13081
  yaw: 1.22365
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
