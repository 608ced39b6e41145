format: prompted-explore/scene-v1
name: low_009
occlusion: low
blocks:
- name: target
  size:
  - 0.04573
  - 0.04573
  - 0.04185
  position:
  - 0.63937
  - -0.0575
  yaw: 0.45231
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.0302
  - 0.05035
  - 0.04921
  position:
  - 0.58216
  - 0.14156
  yaw: -1.79819
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.05662
  - 0.06621
  - 0.05615
  position:
  - 0.67977
  - 0.05
  yaw: -1.45051
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
