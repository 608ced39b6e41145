format: prompted-explore/scene-v1
name: medium_003
occlusion: medium
blocks:
- name: target
  size:
  - 0.05434
  - 0.05434
  - 0.05444
  position:
  - 0.67207
  - -0.04068
  yaw: 0.74828
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03627
  - 0.08274
  - 0.06277
  position:
  - 0.62969
  - -0.00034
  yaw: 2.31908
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03148
  - 0.07405
  - 0.06258
  position:
  - 0.71135
  - -0.08098
  yaw: -0.82251
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03538
  - 0.06465
  - 0.04158
  position:
  - 0.6771
  - -0.16337
  yaw: 1.75991
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
