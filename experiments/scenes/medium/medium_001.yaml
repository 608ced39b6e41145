format: prompted-explore/scene-v1
name: medium_001
occlusion: medium
blocks:
- name: target
  size:
  - 0.04968
  - 0.04968
  - 0.04632
  position:
  - 0.66426
  - 0.0007
  yaw: -0.37193
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03713
  - 0.07541
  - 0.06031
  position:
  - 0.71022
  - -0.02169
  yaw: -0.37193
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04357
  - 0.07844
  - 0.05738
  position:
  - 0.60716
  - 0.0163
  yaw: 2.76966
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.05634
  - 0.03867
  - 0.05796
  position:
  - 0.62966
  - -0.17292
  yaw: -2.79894
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.03023
  - 0.06335
  - 0.04636
  position:
  - 0.6057
  - 0.17628
  yaw: -1.23775
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
