format: prompted-explore/scene-v1
name: low_010
occlusion: low
blocks:
- name: target
  size:
  - 0.04583
  - 0.04583
  - 0.04123
  position:
  - 0.67492
  - 0.07621
  yaw: 0.01402
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03405
  - 0.06959
  - 0.04012
  position:
  - 0.59354
  - -0.10926
  yaw: 1.66319
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04261
  - 0.03801
  - 0.05273
  position:
  - 0.71452
  - -0.14092
  yaw: 0.33784
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
