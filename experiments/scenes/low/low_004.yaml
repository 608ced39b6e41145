format: prompted-explore/scene-v1
name: low_004
occlusion: low
blocks:
- name: target
  size:
  - 0.05256
  - 0.05256
  - 0.04927
  position:
  - 0.65987
  - 0.06209
  yaw: -0.60302
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.05732
  - 0.05154
  - 0.05493
  position:
  - 0.64952
  - -0.1396
  yaw: -2.34441
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.05135
  - 0.05008
  - 0.05654
  position:
  - 0.64446
  - 0.16585
  yaw: 2.74386
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03654
  - 0.0427
  - 0.04791
  position:
  - 0.57542
  - -0.1603
  yaw: 1.02216
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
