format: prompted-explore/scene-v1
name: low_001
occlusion: low
blocks:
- name: target
  size:
  - 0.05128
  - 0.05128
  - 0.0495
  position:
  - 0.64191
  - 0.02697
  yaw: 0.24472
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04314
  - 0.04203
  - 0.05563
  position:
  - 0.62845
  - -0.16449
  yaw: 2.924
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03091
  - 0.03602
  - 0.04932
  position:
  - 0.60326
  - -0.05935
  yaw: 0.42452
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.05874
  - 0.07682
  - 0.04148
  position:
  - 0.70653
  - -0.11958
  yaw: 1.95679
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
