format: prompted-explore/scene-v1
name: high_001
occlusion: high
blocks:
- name: target
  size:
  - 0.04781
  - 0.04781
  - 0.05207
  position:
  - 0.65291
  - 0.05239
  yaw: -0.61417
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.0315
  - 0.0756
  - 0.06535
  position:
  - 0.69227
  - 0.01945
  yaw: -0.61417
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03587
  - 0.06608
  - 0.06213
  position:
  - 0.68185
  - 0.09454
  yaw: 0.95663
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04366
  - 0.07281
  - 0.05953
  position:
  - 0.60563
  - 0.08686
  yaw: 2.52743
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.05245
  - 0.0769
  - 0.04663
  position:
  - 0.66646
  - -0.16789
  yaw: 0.56519
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
