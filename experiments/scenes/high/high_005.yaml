format: prompted-explore/scene-v1
name: high_005
occlusion: high
blocks:
- name: target
  size:
  - 0.04787
  - 0.04787
  - 0.04918
  position:
  - 0.63658
  - -0.05744
  yaw: 0.41647
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03653
  - 0.07712
  - 0.06185
  position:
  - 0.68545
  - -0.03472
  yaw: 0.41647
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03532
  - 0.06483
  - 0.06255
  position:
  - 0.61544
  - -0.00912
  yaw: 1.98727
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03511
  - 0.07984
  - 0.06116
  position:
  - 0.58879
  - -0.0798
  yaw: -2.72512
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.03862
  - 0.03814
  - 0.04964
  position:
  - 0.7175
  - 0.14458
  yaw: 1.15053
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.04678
  - 0.04741
  - 0.0436
  position:
  - 0.64812
  - 0.09182
  yaw: -2.30856
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block6
  size:
  - 0.03442
  - 0.05182
  - 0.0507
  position:
  - 0.58592
  - 0.1741
  yaw: -1.34658
  color:
  - 0.3
  - 0.7
  - 0.75
  - 1.0
  mass: 0.1
  target: false
