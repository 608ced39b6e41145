format: prompted-explore/scene-v1
name: high_003
occlusion: high
blocks:
- name: target
  size:
  - 0.05394
  - 0.05394
  - 0.05096
  position:
  - 0.65917
  - 0.0726
  yaw: 0.41224
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03341
  - 0.08235
  - 0.06315
  position:
  - 0.63433
  - 0.12005
  yaw: 1.98304
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03791
  - 0.06564
  - 0.05742
  position:
  - 0.61123
  - 0.05263
  yaw: -2.72935
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03122
  - 0.07615
  - 0.06019
  position:
  - 0.67882
  - 0.02605
  yaw: -1.15856
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.03485
  - 0.05059
  - 0.05972
  position:
  - 0.67961
  - -0.11331
  yaw: 0.52274
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
