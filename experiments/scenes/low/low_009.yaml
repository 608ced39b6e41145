format: prompted-explore/scene-v1
name: low_009
occlusion: low
blocks:
- name: target
  size:
  - 0.05378
  - 0.05378
  - 0.05486
  position:
  - 0.67113
  - 0.03372
  yaw: 0.73835
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.05045
  - 0.05665
  - 0.04603
  position:
  - 0.7285
  - -0.17101
  yaw: -1.5612
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.0539
  - 0.0724
  - 0.0488
  position:
  - 0.66715
  - 0.15166
  yaw: -2.64013
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.0461
  - 0.06622
  - 0.05419
  position:
  - 0.63134
  - -0.17234
  yaw: 2.82565
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
