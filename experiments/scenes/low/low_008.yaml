format: prompted-explore/scene-v1
name: low_008
occlusion: low
blocks:
- name: target
  size:
  - 0.05098
  - 0.05098
  - 0.05233
  position:
  - 0.62966
  - 0.04892
  yaw: 0.63952
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.05582
  - 0.06044
  - 0.04908
  position:
  - 0.69741
  - -0.07769
  yaw: -2.79339
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03866
  - 0.06828
  - 0.05928
  position:
  - 0.62634
  - -0.08156
  yaw: 0.5269
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
