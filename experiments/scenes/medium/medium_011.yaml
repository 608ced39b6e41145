format: prompted-explore/scene-v1
name: medium_011
occlusion: medium
blocks:
- name: target
  size:
  - 0.04671
  - 0.04671
  - 0.04317
  position:
  - 0.63419
  - -0.0647
  yaw: 0.0074
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03054
  - 0.07362
  - 0.05603
  position:
  - 0.67687
  - -0.06518
  yaw: 0.0074
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03451
  - 0.06157
  - 0.05484
  position:
  - 0.62748
  - -0.01952
  yaw: 1.5782
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04684
  - 0.03395
  - 0.05767
  position:
  - 0.72959
  - 0.10267
  yaw: -2.60312
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.05076
  - 0.07621
  - 0.04771
  position:
  - 0.58362
  - 0.09487
  yaw: 2.23781
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.04103
  - 0.0378
  - 0.04726
  position:
  - 0.6587
  - 0.06285
  yaw: -1.72706
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
