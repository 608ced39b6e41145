format: prompted-explore/scene-v1
name: high_009
occlusion: high
blocks:
- name: target
  size:
  - 0.04638
  - 0.04638
  - 0.04165
  position:
  - 0.67122
  - -0.01599
  yaw: -0.18566
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.0385
  - 0.05519
  - 0.05294
  position:
  - 0.72613
  - -0.02959
  yaw: -0.18566
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.0446
  - 0.06804
  - 0.04883
  position:
  - 0.68066
  - 0.03277
  yaw: 1.38514
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03471
  - 0.0721
  - 0.05291
  position:
  - 0.66745
  - -0.06736
  yaw: -1.75646
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.03289
  - 0.07968
  - 0.05953
  position:
  - 0.61671
  - 0.09938
  yaw: -3.05593
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.03978
  - 0.0756
  - 0.04119
  position:
  - 0.71507
  - 0.1188
  yaw: 0.90588
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
