format: prompted-explore/scene-v1
name: high_001
occlusion: high
blocks:
- name: target
  size:
  - 0.05427
  - 0.05427
  - 0.05873
  position:
  - 0.63883
  - 0.0737
  yaw: -0.49051
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03403
  - 0.07897
  - 0.07288
  position:
  - 0.68246
  - 0.05228
  yaw: -0.49051
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03519
  - 0.08124
  - 0.06526
  position:
  - 0.58399
  - 0.09664
  yaw: 2.65109
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03606
  - 0.06715
  - 0.06894
  position:
  - 0.60627
  - 0.02337
  yaw: -2.0613
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.05024
  - 0.07238
  - 0.05854
  position:
  - 0.7022
  - -0.12945
  yaw: 3.13184
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
