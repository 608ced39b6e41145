format: prompted-explore/scene-v1
name: low_006
occlusion: low
blocks:
- name: target
  size:
  - 0.04604
  - 0.04604
  - 0.04533
  position:
  - 0.64569
  - -0.001
  yaw: 0.46801
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.05027
  - 0.07723
  - 0.05956
  position:
  - 0.61527
  - 0.15685
  yaw: 1.44695
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
