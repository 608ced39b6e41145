format: prompted-explore/scene-v1
name: medium_001
occlusion: medium
blocks:
- name: target
  size:
  - 0.05279
  - 0.05279
  - 0.04826
  position:
  - 0.6529
  - -0.05507
  yaw: -0.13019
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03571
  - 0.08114
  - 0.05965
  position:
  - 0.59748
  - -0.04626
  yaw: 3.0114
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03798
  - 0.08204
  - 0.05427
  position:
  - 0.71066
  - -0.06338
  yaw: -0.13019
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03082
  - 0.04884
  - 0.04019
  position:
  - 0.68056
  - 0.07819
  yaw: -2.62681
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.0436
  - 0.04099
  - 0.05778
  position:
  - 0.57407
  - -0.16947
  yaw: -2.92366
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
