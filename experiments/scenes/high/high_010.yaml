format: prompted-explore/scene-v1
name: high_010
occlusion: high
blocks:
- name: target
  size:
  - 0.05048
  - 0.05048
  - 0.05206
  position:
  - 0.64195
  - 0.00266
  yaw: -0.02926
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03335
  - 0.07511
  - 0.06658
  position:
  - 0.68905
  - -0.00398
  yaw: -0.02926
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03489
  - 0.07589
  - 0.06446
  position:
  - 0.58525
  - -0.00128
  yaw: 3.11234
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04131
  - 0.06372
  - 0.06195
  position:
  - 0.6362
  - -0.04823
  yaw: -1.60005
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.03763
  - 0.05013
  - 0.0422
  position:
  - 0.60545
  - -0.119
  yaw: -1.33808
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.05841
  - 0.04946
  - 0.05647
  position:
  - 0.68994
  - -0.15579
  yaw: -0.97517
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
