format: prompted-explore/scene-v1
name: high_000
occlusion: high
blocks:
- name: target
  size:
  - 0.04517
  - 0.04517
  - 0.04279
  position:
  - 0.65692
  - -0.05545
  yaw: -0.71022
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04036
  - 0.07928
  - 0.05548
  position:
  - 0.69492
  - -0.09021
  yaw: -0.71022
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03243
  - 0.05787
  - 0.05511
  position:
  - 0.68437
  - -0.02254
  yaw: 0.86057
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04124
  - 0.07171
  - 0.05489
  position:
  - 0.61395
  - -0.02383
  yaw: 2.43137
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.04989
  - 0.06729
  - 0.04056
  position:
  - 0.64856
  - 0.12195
  yaw: 1.42712
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.03632
  - 0.05138
  - 0.05327
  position:
  - 0.6692
  - 0.05096
  yaw: 1.75113
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
