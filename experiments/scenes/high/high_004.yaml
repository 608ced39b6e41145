format: prompted-explore/scene-v1
name: high_004
occlusion: high
blocks:
- name: target
  size:
  - 0.05163
  - 0.05163
  - 0.054
  position:
  - 0.6722
  - 0.07094
  yaw: -0.19933
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03651
  - 0.07682
  - 0.06873
  position:
  - 0.72613
  - 0.06214
  yaw: -0.19933
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03287
  - 0.06373
  - 0.06159
  position:
  - 0.68456
  - 0.12467
  yaw: 1.37147
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04307
  - 0.08039
  - 0.06545
  position:
  - 0.61889
  - 0.08444
  yaw: 2.94226
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.0314
  - 0.03356
  - 0.05237
  position:
  - 0.63276
  - -0.15283
  yaw: -2.14665
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.03267
  - 0.03387
  - 0.0527
  position:
  - 0.71055
  - -0.11426
  yaw: -1.83543
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
