format: prompted-explore/scene-v1
name: medium_010
occlusion: medium
blocks:
- name: target
  size:
  - 0.05368
  - 0.05368
  - 0.05576
  position:
  - 0.63281
  - 0.0312
  yaw: -0.0234
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03951
  - 0.08238
  - 0.0655
  position:
  - 0.57284
  - 0.03115
  yaw: 3.11819
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04292
  - 0.08046
  - 0.06238
  position:
  - 0.69221
  - 0.02509
  yaw: -0.0234
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04567
  - 0.06045
  - 0.05613
  position:
  - 0.7001
  - 0.1203
  yaw: 1.94033
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.03559
  - 0.07763
  - 0.05255
  position:
  - 0.70565
  - -0.09383
  yaw: -2.42876
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
