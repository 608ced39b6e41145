format: prompted-explore/scene-v1
name: medium_004
occlusion: medium
blocks:
- name: target
  size:
  - 0.04572
  - 0.04572
  - 0.05002
  position:
  - 0.64555
  - -0.01948
  yaw: 0.1977
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03514
  - 0.07736
  - 0.05698
  position:
  - 0.60143
  - -0.0281
  yaw: -2.9439
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03842
  - 0.06766
  - 0.06107
  position:
  - 0.696
  - -0.01125
  yaw: 0.1977
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.05685
  - 0.03524
  - 0.04473
  position:
  - 0.72232
  - 0.15508
  yaw: -1.46087
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.05008
  - 0.06333
  - 0.05289
  position:
  - 0.58115
  - -0.17793
  yaw: -1.62477
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.05483
  - 0.06467
  - 0.05077
  position:
  - 0.72484
  - -0.14903
  yaw: 2.6229
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
