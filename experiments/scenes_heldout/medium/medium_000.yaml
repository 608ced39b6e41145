format: prompted-explore/scene-v1
name: medium_000
occlusion: medium
blocks:
- name: target
  size:
  - 0.04855
  - 0.04855
  - 0.05211
  position:
  - 0.65498
  - 0.07128
  yaw: -0.52665
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04363
  - 0.06181
  - 0.05818
  position:
  - 0.68344
  - 0.11416
  yaw: 1.04415
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04413
  - 0.07729
  - 0.05956
  position:
  - 0.61057
  - 0.10019
  yaw: 2.61494
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.05293
  - 0.0415
  - 0.05598
  position:
  - 0.63265
  - -0.17429
  yaw: 0.39676
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
