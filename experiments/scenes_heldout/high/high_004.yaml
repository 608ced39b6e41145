format: prompted-explore/scene-v1
name: high_004
occlusion: high
blocks:
- name: target
  size:
  - 0.04986
  - 0.04986
  - 0.04738
  position:
  - 0.66842
  - 0.06008
  yaw: 0.69706
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03916
  - 0.07657
  - 0.05484
  position:
  - 0.70651
  - 0.09262
  yaw: 0.69706
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03123
  - 0.05852
  - 0.05584
  position:
  - 0.63452
  - 0.09785
  yaw: 2.26785
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04428
  - 0.0775
  - 0.06034
  position:
  - 0.62372
  - 0.02601
  yaw: -2.44454
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.05341
  - 0.05662
  - 0.04028
  position:
  - 0.60926
  - -0.10759
  yaw: 2.80325
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.03332
  - 0.04991
  - 0.0447
  position:
  - 0.57226
  - -0.0377
  yaw: 2.2711
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
