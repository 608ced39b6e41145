format: prompted-explore/scene-v1
name: high_002
occlusion: high
blocks:
- name: target
  size:
  - 0.05455
  - 0.05455
  - 0.05896
  position:
  - 0.66037
  - 0.00479
  yaw: -0.41411
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04144
  - 0.08261
  - 0.0688
  position:
  - 0.70707
  - -0.02222
  yaw: -0.41411
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04009
  - 0.08051
  - 0.06663
  position:
  - 0.60979
  - 0.02782
  yaw: 2.72748
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03463
  - 0.06244
  - 0.06777
  position:
  - 0.63841
  - -0.04191
  yaw: -1.98491
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.03943
  - 0.0532
  - 0.05812
  position:
  - 0.58851
  - 0.15552
  yaw: -1.37091
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.04314
  - 0.07318
  - 0.05519
  position:
  - 0.57978
  - -0.12262
  yaw: 1.90664
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block6
  size:
  - 0.05402
  - 0.05334
  - 0.04144
  position:
  - 0.69475
  - -0.14898
  yaw: -0.03683
  color:
  - 0.3
  - 0.7
  - 0.75
  - 1.0
  mass: 0.1
  target: false
