format: prompted-explore/scene-v1
name: low_003
occlusion: low
blocks:
- name: target
  size:
  - 0.05019
  - 0.05019
  - 0.05507
  position:
  - 0.64171
  - 0.02763
  yaw: 0.57098
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.0417
  - 0.06547
  - 0.05942
  position:
  - 0.6797
  - -0.17718
  yaw: -0.23205
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
