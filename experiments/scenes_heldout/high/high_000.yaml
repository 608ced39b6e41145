format: prompted-explore/scene-v1
name: high_000
occlusion: high
blocks:
- name: target
  size:
  - 0.04938
  - 0.04938
  - 0.05026
  position:
  - 0.66859
  - 0.00057
  yaw: 0.12831
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03388
  - 0.07093
  - 0.05959
  position:
  - 0.7159
  - 0.01163
  yaw: 0.12831
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03085
  - 0.05731
  - 0.06099
  position:
  - 0.66236
  - 0.0468
  yaw: 1.69911
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04232
  - 0.07398
  - 0.06099
  position:
  - 0.61505
  - 0.00078
  yaw: -3.01328
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.03704
  - 0.04809
  - 0.05351
  position:
  - 0.57827
  - -0.15477
  yaw: -0.85581
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.04127
  - 0.04023
  - 0.04101
  position:
  - 0.58951
  - 0.14882
  yaw: -0.7783
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block6
  size:
  - 0.05979
  - 0.0348
  - 0.04327
  position:
  - 0.7209
  - 0.10098
  yaw: -1.88585
  color:
  - 0.3
  - 0.7
  - 0.75
  - 1.0
  mass: 0.1
  target: false
