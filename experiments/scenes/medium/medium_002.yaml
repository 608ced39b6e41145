format: prompted-explore/scene-v1
name: medium_002
occlusion: medium
blocks:
- name: target
  size:
  - 0.05236
  - 0.05236
  - 0.05454
  position:
  - 0.63597
  - 0.03078
  yaw: 0.5844
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03455
  - 0.08217
  - 0.0645
  position:
  - 0.66616
  - -0.01006
  yaw: -0.98639
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03579
  - 0.07543
  - 0.06847
  position:
  - 0.60314
  - 0.07382
  yaw: 2.1552
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.05454
  - 0.04772
  - 0.0454
  position:
  - 0.72297
  - -0.10245
  yaw: 1.49222
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.05061
  - 0.0748
  - 0.05053
  position:
  - 0.57456
  - -0.11309
  yaw: -1.79446
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
