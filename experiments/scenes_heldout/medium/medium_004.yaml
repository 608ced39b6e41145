format: prompted-explore/scene-v1
name: medium_004
occlusion: medium
blocks:
- name: target
  size:
  - 0.04758
  - 0.04758
  - 0.04443
  position:
  - 0.64511
  - -0.05431
  yaw: -0.58345
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03582
  - 0.07469
  - 0.05688
  position:
  - 0.61875
  - -0.09952
  yaw: -2.15425
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03412
  - 0.07165
  - 0.05513
  position:
  - 0.69182
  - -0.07976
  yaw: -0.58345
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.05161
  - 0.04991
  - 0.04991
  position:
  - 0.57593
  - 0.12438
  yaw: 2.96202
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.04709
  - 0.04108
  - 0.05411
  position:
  - 0.70681
  - 0.15697
  yaw: 0.56432
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
