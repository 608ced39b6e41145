format: prompted-explore/scene-v1
name: medium_005
occlusion: medium
blocks:
- name: target
  size:
  - 0.05229
  - 0.05229
  - 0.05489
  position:
  - 0.66533
  - 0.00607
  yaw: -0.30666
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03572
  - 0.07959
  - 0.06208
  position:
  - 0.67689
  - 0.06239
  yaw: 1.26414
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03572
  - 0.07619
  - 0.06866
  position:
  - 0.65626
  - -0.04533
  yaw: -1.87746
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03566
  - 0.07579
  - 0.04822
  position:
  - 0.62404
  - -0.16766
  yaw: 1.66315
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.05079
  - 0.07265
  - 0.05735
  position:
  - 0.7179
  - -0.13529
  yaw: -0.01741
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.05512
  - 0.0665
  - 0.0407
  position:
  - 0.6797
  - 0.17403
  yaw: 2.1207
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
