format: prompted-explore/scene-v1
name: high_008
occlusion: high
blocks:
- name: target
  size:
  - 0.04671
  - 0.04671
  - 0.04938
  position:
  - 0.66678
  - -0.00802
  yaw: 0.21756
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03162
  - 0.07681
  - 0.05541
  position:
  - 0.71594
  - 0.00743
  yaw: 0.21756
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03952
  - 0.07561
  - 0.05817
  position:
  - 0.61305
  - -0.0259
  yaw: -2.92404
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.0333
  - 0.06556
  - 0.05673
  position:
  - 0.67563
  - -0.05168
  yaw: -1.35324
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.03616
  - 0.0746
  - 0.04354
  position:
  - 0.64541
  - -0.1767
  yaw: 2.03354
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.03241
  - 0.0533
  - 0.05236
  position:
  - 0.62871
  - -0.13245
  yaw: -1.03584
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block6
  size:
  - 0.04711
  - 0.05391
  - 0.04249
  position:
  - 0.72304
  - 0.17155
  yaw: -2.9958
  color:
  - 0.3
  - 0.7
  - 0.75
  - 1.0
  mass: 0.1
  target: false
