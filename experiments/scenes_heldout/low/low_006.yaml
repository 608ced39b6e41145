format: prompted-explore/scene-v1
name: low_006
occlusion: low
blocks:
- name: target
  size:
  - 0.05483
  - 0.05483
  - 0.05764
  position:
  - 0.67224
  - 0.0335
  yaw: -0.68752
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04193
  - 0.05062
  - 0.05435
  position:
  - 0.65749
  - 0.16002
  yaw: 1.45856
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04271
  - 0.04621
  - 0.04726
  position:
  - 0.63784
  - -0.17305
  yaw: -2.23934
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.05467
  - 0.06603
  - 0.04606
  position:
  - 0.58224
  - 0.1221
  yaw: -1.03774
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
