format: prompted-explore/scene-v1
name: low_011
occlusion: low
blocks:
- name: target
  size:
  - 0.04946
  - 0.04946
  - 0.04619
  position:
  - 0.63053
  - 0.02987
  yaw: -0.00129
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03754
  - 0.03678
  - 0.05794
  position:
  - 0.57039
  - 0.16406
  yaw: -0.37479
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04987
  - 0.04943
  - 0.04457
  position:
  - 0.61895
  - -0.09686
  yaw: -1.05787
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
