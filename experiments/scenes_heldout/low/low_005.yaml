format: prompted-explore/scene-v1
name: low_005
occlusion: low
blocks:
- name: target
  size:
  - 0.04564
  - 0.04564
  - 0.04985
  position:
  - 0.65742
  - -0.00531
  yaw: -0.718
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.0331
  - 0.04897
  - 0.05507
  position:
  - 0.70267
  - -0.14775
  yaw: -0.02998
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
