format: prompted-explore/scene-v1
name: high_011
occlusion: high
blocks:
- name: target
  size:
  - 0.05272
  - 0.05272
  - 0.05712
  position:
  - 0.6658
  - 0.06527
  yaw: 0.72193
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03742
  - 0.07729
  - 0.06489
  position:
  - 0.69956
  - 0.10305
  yaw: 0.72193
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03838
  - 0.05664
  - 0.07097
  position:
  - 0.63063
  - 0.10563
  yaw: 2.29273
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04321
  - 0.07771
  - 0.06694
  position:
  - 0.62567
  - 0.03118
  yaw: -2.41966
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.05669
  - 0.05362
  - 0.04034
  position:
  - 0.57648
  - -0.06201
  yaw: -0.67958
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.04317
  - 0.07416
  - 0.04071
  position:
  - 0.58887
  - 0.16704
  yaw: -2.49512
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block6
  size:
  - 0.05363
  - 0.06967
  - 0.05234
  position:
  - 0.65121
  - -0.11431
  yaw: -2.14102
  color:
  - 0.3
  - 0.7
  - 0.75
  - 1.0
  mass: 0.1
  target: false
