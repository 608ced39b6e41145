format: prompted-explore/scene-v1
name: high_011
occlusion: high
blocks:
- name: target
  size:
  - 0.04614
  - 0.04614
  - 0.04246
  position:
  - 0.67001
  - -0.03124
  yaw: 0.6568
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
  - 0.07767
  - 0.04906
  position:
  - 0.63396
  - 0.00957
  yaw: 2.22759
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04089
  - 0.06455
  - 0.04951
  position:
  - 0.6237
  - -0.06549
  yaw: -2.4848
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04126
  - 0.07432
  - 0.05618
  position:
  - 0.70288
  - -0.07712
  yaw: -0.914
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.0326
  - 0.05618
  - 0.05291
  position:
  - 0.69502
  - -0.15452
  yaw: -1.18362
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
