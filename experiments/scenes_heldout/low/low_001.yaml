format: prompted-explore/scene-v1
name: low_001
occlusion: low
blocks:
- name: target
  size:
  - 0.05345
  - 0.05345
  - 0.05494
  position:
  - 0.65005
  - -0.0134
  yaw: -0.51908
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03388
  - 0.04756
  - 0.05335
  position:
  - 0.7052
  - 0.15002
  yaw: 2.33434
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
