format: prompted-explore/scene-v1
name: medium_006
occlusion: medium
blocks:
- name: target
  size:
  - 0.05457
  - 0.05457
  - 0.05705
  position:
  - 0.62771
  - 0.03007
  yaw: -0.4923
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04296
  - 0.07753
  - 0.07197
  position:
  - 0.57867
  - 0.05377
  yaw: 2.64929
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04229
  - 0.07302
  - 0.06443
  position:
  - 0.60483
  - -0.02648
  yaw: -2.0631
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03992
  - 0.03908
  - 0.05141
  position:
  - 0.71109
  - -0.10744
  yaw: 1.22263
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.03478
  - 0.06463
  - 0.04886
  position:
  - 0.57791
  - -0.11525
  yaw: 0.69294
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.05109
  - 0.04427
  - 0.04595
  position:
  - 0.59893
  - 0.16748
  yaw: -0.98724
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
