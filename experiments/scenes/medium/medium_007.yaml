format: prompted-explore/scene-v1
name: medium_007
occlusion: medium
blocks:
- name: target
  size:
  - 0.05347
  - 0.05347
  - 0.05459
  position:
  - 0.66569
  - -0.04835
  yaw: -0.2541
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03234
  - 0.08154
  - 0.06951
  position:
  - 0.72047
  - -0.06032
  yaw: -0.2541
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03135
  - 0.07735
  - 0.06409
  position:
  - 0.62097
  - -0.03318
  yaw: 2.88749
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04781
  - 0.03413
  - 0.05086
  position:
  - 0.66052
  - 0.17609
  yaw: -1.47167
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.03364
  - 0.04927
  - 0.05671
  position:
  - 0.65122
  - 0.10197
  yaw: -1.23587
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.03622
  - 0.04383
  - 0.05581
  position:
  - 0.57546
  - 0.08821
  yaw: 0.99944
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
