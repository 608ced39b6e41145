format: prompted-explore/scene-v1
name: low_002
occlusion: low
blocks:
- name: target
  size:
  - 0.04796
  - 0.04796
  - 0.05014
  position:
  - 0.66753
  - 0.07674
  yaw: 0.34368
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04885
  - 0.06696
  - 0.04159
  position:
  - 0.67607
  - -0.06425
  yaw: -2.12705
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.05233
  - 0.06858
  - 0.0554
  position:
  - 0.58254
  - -0.10363
  yaw: 2.48428
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.05356
  - 0.06221
  - 0.04401
  position:
  - 0.65239
  - -0.17407
  yaw: 2.36034
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
