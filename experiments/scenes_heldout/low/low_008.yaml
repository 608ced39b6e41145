format: prompted-explore/scene-v1
name: low_008
occlusion: low
blocks:
- name: target
  size:
  - 0.05033
  - 0.05033
  - 0.04763
  position:
  - 0.62577
  - -0.03363
  yaw: -0.78485
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04297
  - 0.04504
  - 0.04098
  position:
  - 0.58215
  - 0.08982
  yaw: -2.61026
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03005
  - 0.0771
  - 0.05785
  position:
  - 0.66589
  - 0.16498
  yaw: 2.97665
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03236
  - 0.05991
  - 0.0545
  position:
  - 0.72137
  - 0.08243
  yaw: 1.1866
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
