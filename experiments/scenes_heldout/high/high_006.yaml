format: prompted-explore/scene-v1
name: high_006
occlusion: high
blocks:
- name: target
  size:
  - 0.04881
  - 0.04881
  - 0.05153
  position:
  - 0.65285
  - -0.00194
  yaw: -0.49462
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04176
  - 0.06964
  - 0.06549
  position:
  - 0.69956
  - -0.03133
  yaw: -0.49462
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04232
  - 0.05967
  - 0.06468
  position:
  - 0.68152
  - 0.04837
  yaw: 1.07618
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03335
  - 0.07341
  - 0.06456
  position:
  - 0.61048
  - 0.02094
  yaw: 2.64697
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.04134
  - 0.06281
  - 0.04906
  position:
  - 0.63565
  - 0.1643
  yaw: -0.06393
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.03826
  - 0.0329
  - 0.04077
  position:
  - 0.69839
  - 0.1754
  yaw: 0.80206
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block6
  size:
  - 0.05015
  - 0.0611
  - 0.04838
  position:
  - 0.67424
  - -0.16556
  yaw: -0.70939
  color:
  - 0.3
  - 0.7
  - 0.75
  - 1.0
  mass: 0.1
  target: false
