format: prompted-explore/scene-v1
name: low_004
occlusion: low
blocks:
- name: target
  size:
  - 0.04564
  - 0.04564
  - 0.04234
  position:
  - 0.63789
  - 0.00931
  yaw: 0.14151
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.0307
  - 0.03722
  - 0.0568
  position:
  - 0.66266
  - -0.14817
  yaw: 1.83894
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
