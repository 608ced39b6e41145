format: prompted-explore/scene-v1
name: low_011
occlusion: low
blocks:
- name: target
  size:
  - 0.04661
  - 0.04661
  - 0.05014
  position:
  - 0.62869
  - -0.06642
  yaw: -0.42256
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.05353
  - 0.07202
  - 0.05761
  position:
  - 0.6907
  - 0.14185
  yaw: 2.6867
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03152
  - 0.05917
  - 0.05859
  position:
  - 0.6891
  - 0.03797
  yaw: -0.08522
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
