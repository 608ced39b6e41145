format: prompted-explore/scene-v1
name: low_005
occlusion: low
blocks:
- name: target
  size:
  - 0.04816
  - 0.04816
  - 0.05037
  position:
  - 0.66201
  - -0.04573
  yaw: -0.66786
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.05642
  - 0.06011
  - 0.04149
  position:
  - 0.58338
  - 0.15555
  yaw: -2.3562
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04985
  - 0.04654
  - 0.04257
  position:
  - 0.71326
  - 0.08333
  yaw: -1.74326
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.038
  - 0.0747
  - 0.04612
  position:
  - 0.57916
  - -0.0756
  yaw: -0.72476
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
