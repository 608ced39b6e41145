format: prompted-explore/scene-v1
name: high_008
occlusion: high
blocks:
- name: target
  size:
  - 0.04596
  - 0.04596
  - 0.04592
  position:
  - 0.64091
  - 0.02435
  yaw: 0.08889
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04122
  - 0.06705
  - 0.05922
  position:
  - 0.69816
  - 0.0303
  yaw: 0.08889
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03448
  - 0.07246
  - 0.05565
  position:
  - 0.6409
  - 0.07918
  yaw: 1.65969
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.0386
  - 0.0789
  - 0.058
  position:
  - 0.64477
  - -0.03059
  yaw: -1.4819
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.03316
  - 0.03238
  - 0.04732
  position:
  - 0.62068
  - -0.13624
  yaw: -0.23505
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.05558
  - 0.03481
  - 0.04053
  position:
  - 0.60805
  - 0.16066
  yaw: -1.46251
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block6
  size:
  - 0.05618
  - 0.05039
  - 0.04083
  position:
  - 0.7268
  - 0.13423
  yaw: -0.74225
  color:
  - 0.3
  - 0.7
  - 0.75
  - 1.0
  mass: 0.1
  target: false
