format: prompted-explore/scene-v1
name: medium_011
occlusion: medium
blocks:
- name: target
  size:
  - 0.04914
  - 0.04914
  - 0.0482
  position:
  - 0.67142
  - -0.03317
  yaw: -0.56527
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03424
  - 0.07402
  - 0.06126
  position:
  - 0.62771
  - -7.0e-05
  yaw: 2.57632
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03207
  - 0.07193
  - 0.06024
  position:
  - 0.64113
  - -0.07495
  yaw: -2.13607
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03724
  - 0.07768
  - 0.04653
  position:
  - 0.60664
  - 0.1576
  yaw: 0.53709
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
