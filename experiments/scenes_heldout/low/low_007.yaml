format: prompted-explore/scene-v1
name: low_007
occlusion: low
blocks:
- name: target
  size:
  - 0.04875
  - 0.04875
  - 0.04638
  position:
  - 0.6547
  - -0.0764
  yaw: -0.28394
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.05891
  - 0.03035
  - 0.0491
  position:
  - 0.59115
  - 0.15874
  yaw: -2.39596
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03817
  - 0.04639
  - 0.05647
  position:
  - 0.72972
  - 0.12247
  yaw: -0.2472
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03359
  - 0.05494
  - 0.04444
  position:
  - 0.58702
  - 0.05706
  yaw: -0.46338
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
