format: prompted-explore/scene-v1
name: medium_009
occlusion: medium
blocks:
- name: target
  size:
  - 0.05465
  - 0.05465
  - 0.05283
  position:
  - 0.65315
  - -0.01497
  yaw: -0.2205
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03956
  - 0.07457
  - 0.06364
  position:
  - 0.63297
  - -0.07284
  yaw: -1.7913
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03483
  - 0.08438
  - 0.06326
  position:
  - 0.70331
  - -0.02285
  yaw: -0.2205
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03931
  - 0.05512
  - 0.04154
  position:
  - 0.62841
  - -0.17666
  yaw: 1.77126
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
