format: prompted-explore/scene-v1
name: high_002
occlusion: high
blocks:
- name: target
  size:
  - 0.04777
  - 0.04777
  - 0.05026
  position:
  - 0.64622
  - 0.01206
  yaw: -0.299
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04085
  - 0.06465
  - 0.06157
  position:
  - 0.70189
  - -0.0045
  yaw: -0.299
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04304
  - 0.06895
  - 0.06171
  position:
  - 0.66267
  - 0.06708
  yaw: 1.2718
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04392
  - 0.06936
  - 0.06289
  position:
  - 0.62631
  - -0.04115
  yaw: -1.86979
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.05983
  - 0.03348
  - 0.04696
  position:
  - 0.6468
  - -0.1533
  yaw: 1.05365
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.03171
  - 0.06903
  - 0.0417
  position:
  - 0.57173
  - 0.13119
  yaw: 1.17299
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
