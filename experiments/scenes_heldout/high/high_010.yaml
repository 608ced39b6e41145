format: prompted-explore/scene-v1
name: high_010
occlusion: high
blocks:
- name: target
  size:
  - 0.05103
  - 0.05103
  - 0.05032
  position:
  - 0.65446
  - -0.0212
  yaw: 0.61164
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.0316
  - 0.07247
  - 0.06098
  position:
  - 0.6959
  - 0.01114
  yaw: 0.61164
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03821
  - 0.07794
  - 0.06119
  position:
  - 0.6119
  - -0.05017
  yaw: -2.52995
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03719
  - 0.06307
  - 0.06432
  position:
  - 0.68525
  - -0.06133
  yaw: -0.95916
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.05661
  - 0.07714
  - 0.04103
  position:
  - 0.63772
  - -0.17201
  yaw: 0.30539
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
