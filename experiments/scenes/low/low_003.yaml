format: prompted-explore/scene-v1
name: low_003
occlusion: low
blocks:
- name: target
  size:
  - 0.05042
  - 0.05042
  - 0.04589
  position:
  - 0.67497
  - 0.03797
  yaw: 0.68763
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04294
  - 0.05957
  - 0.0402
  position:
  - 0.58735
  - -0.06084
  yaw: -0.55752
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
