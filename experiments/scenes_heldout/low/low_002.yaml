format: prompted-explore/scene-v1
name: low_002
occlusion: low
blocks:
- name: target
  size:
  - 0.05252
  - 0.05252
  - 0.05151
  position:
  - 0.65306
  - -0.01876
  yaw: 0.20379
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04672
  - 0.06931
  - 0.05524
  position:
  - 0.63057
  - -0.16877
  yaw: 1.12374
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04612
  - 0.07779
  - 0.04697
  position:
  - 0.68831
  - 0.13782
  yaw: 0.09151
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04251
  - 0.04829
  - 0.05659
  position:
  - 0.57154
  - 0.09968
  yaw: 2.6026
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
