format: prompted-explore/scene-v1
name: medium_005
occlusion: medium
blocks:
- name: target
  size:
  - 0.05271
  - 0.05271
  - 0.05603
  position:
  - 0.66379
  - -0.05335
  yaw: -0.54834
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03477
  - 0.07044
  - 0.06533
  position:
  - 0.6384
  - -0.10051
  yaw: -2.11914
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03565
  - 0.07725
  - 0.06894
  position:
  - 0.71504
  - -0.07817
  yaw: -0.54834
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04705
  - 0.05435
  - 0.04521
  position:
  - 0.6674
  - 0.11065
  yaw: 3.02995
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
