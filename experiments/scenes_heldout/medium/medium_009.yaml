format: prompted-explore/scene-v1
name: medium_009
occlusion: medium
blocks:
- name: target
  size:
  - 0.04673
  - 0.04673
  - 0.04255
  position:
  - 0.67489
  - 0.04902
  yaw: -0.20252
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03384
  - 0.06504
  - 0.05072
  position:
  - 0.62654
  - 0.0617
  yaw: 2.93907
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03189
  - 0.07258
  - 0.05036
  position:
  - 0.72409
  - 0.04553
  yaw: -0.20252
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.05952
  - 0.04901
  - 0.05337
  position:
  - 0.57715
  - -0.09151
  yaw: -0.2655
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
