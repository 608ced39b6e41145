format: prompted-explore/scene-v1
name: high_007
occlusion: high
blocks:
- name: target
  size:
  - 0.04574
  - 0.04574
  - 0.04369
  position:
  - 0.65888
  - -0.00085
  yaw: 0.07341
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03071
  - 0.07484
  - 0.05529
  position:
  - 0.65675
  - 0.04239
  yaw: 1.64421
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03511
  - 0.05765
  - 0.05641
  position:
  - 0.60902
  - -0.00843
  yaw: -3.06818
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03064
  - 0.07066
  - 0.05788
  position:
  - 0.65599
  - -0.05225
  yaw: -1.49738
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.05844
  - 0.03962
  - 0.04318
  position:
  - 0.68319
  - -0.17204
  yaw: -2.22606
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.03313
  - 0.05477
  - 0.05831
  position:
  - 0.57379
  - -0.10825
  yaw: -0.11411
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block6
  size:
  - 0.04129
  - 0.07785
  - 0.04907
  position:
  - 0.62634
  - 0.16947
  yaw: 1.07792
  color:
  - 0.3
  - 0.7
  - 0.75
  - 1.0
  mass: 0.1
  target: false
