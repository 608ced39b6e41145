format: prompted-explore/scene-v1
name: low_000
occlusion: low
blocks:
- name: target
  size:
  - 0.04679
  - 0.04679
  - 0.04819
  position:
  - 0.64353
  - -0.02321
  yaw: -0.05141
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.05715
  - 0.03887
  - 0.05306
  position:
  - 0.61773
  - 0.16811
  yaw: 2.638
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.0441
  - 0.06378
  - 0.05154
  position:
  - 0.6366
  - -0.17935
  yaw: 1.84745
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04847
  - 0.05014
  - 0.05532
  position:
  - 0.58083
  - 0.03845
  yaw: 2.24359
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
