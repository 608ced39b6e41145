format: prompted-explore/scene-v1
name: medium_003
occlusion: medium
blocks:
- name: target
  size:
  - 0.04754
  - 0.04754
  - 0.04303
  position:
  - 0.65327
  - 0.04099
  yaw: -0.67249
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03123
  - 0.07671
  - 0.05699
  position:
  - 0.68287
  - 0.07617
  yaw: 0.8983
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04161
  - 0.06566
  - 0.05741
  position:
  - 0.60552
  - 0.072
  yaw: 2.4691
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.0462
  - 0.03258
  - 0.04893
  position:
  - 0.67445
  - -0.12614
  yaw: 2.03279
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
