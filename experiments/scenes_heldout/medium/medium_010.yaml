format: prompted-explore/scene-v1
name: medium_010
occlusion: medium
blocks:
- name: target
  size:
  - 0.04552
  - 0.04552
  - 0.04778
  position:
  - 0.62802
  - 0.047
  yaw: 0.23043
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03494
  - 0.06313
  - 0.05963
  position:
  - 0.64254
  - 0.00134
  yaw: -1.34037
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03794
  - 0.06436
  - 0.0596
  position:
  - 0.61669
  - 0.09898
  yaw: 1.80122
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03851
  - 0.05384
  - 0.04324
  position:
  - 0.6237
  - -0.16968
  yaw: 0.23318
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.03159
  - 0.04117
  - 0.05291
  position:
  - 0.63167
  - -0.08369
  yaw: 0.57816
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
