format: prompted-explore/scene-v1
name: high_003
occlusion: high
blocks:
- name: target
  size:
  - 0.05382
  - 0.05382
  - 0.05526
  position:
  - 0.64674
  - 0.04962
  yaw: 0.39323
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03475
  - 0.08028
  - 0.06327
  position:
  - 0.70168
  - 0.06941
  yaw: 0.39323
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.0341
  - 0.07623
  - 0.06987
  position:
  - 0.59387
  - 0.03056
  yaw: -2.74837
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04
  - 0.07405
  - 0.06148
  position:
  - 0.66986
  - -0.00368
  yaw: -1.17757
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.04186
  - 0.03986
  - 0.05785
  position:
  - 0.59835
  - -0.12097
  yaw: 0.14195
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
