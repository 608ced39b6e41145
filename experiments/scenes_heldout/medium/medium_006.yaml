format: prompted-explore/scene-v1
name: medium_006
occlusion: medium
blocks:
- name: target
  size:
  - 0.04711
  - 0.04711
  - 0.04966
  position:
  - 0.65688
  - 0.01558
  yaw: -0.77202
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03204
  - 0.07222
  - 0.05884
  position:
  - 0.6934
  - -0.02321
  yaw: -0.77202
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.033
  - 0.07556
  - 0.06107
  position:
  - 0.62232
  - 0.05188
  yaw: 2.36957
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03469
  - 0.06956
  - 0.046
  position:
  - 0.67823
  - -0.11645
  yaw: 2.26066
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
