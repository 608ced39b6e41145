format: prompted-explore/scene-v1
name: medium_000
occlusion: medium
blocks:
- name: target
  size:
  - 0.0499
  - 0.0499
  - 0.05393
  position:
  - 0.66163
  - 0.05361
  yaw: 0.35897
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.0387
  - 0.08052
  - 0.06786
  position:
  - 0.68449
  - 0.00476
  yaw: -1.21182
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03821
  - 0.0777
  - 0.06122
  position:
  - 0.64198
  - 0.10286
  yaw: 1.92977
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.05223
  - 0.05375
  - 0.04289
  position:
  - 0.69545
  - -0.11406
  yaw: 2.4066
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.04635
  - 0.03138
  - 0.04886
  position:
  - 0.6154
  - -0.14947
  yaw: 2.20201
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
