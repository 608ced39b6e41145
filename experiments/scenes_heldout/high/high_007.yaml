format: prompted-explore/scene-v1
name: high_007
occlusion: high
blocks:
- name: target
  size:
  - 0.04677
  - 0.04677
  - 0.04837
  position:
  - 0.64826
  - 0.03721
  yaw: 0.03121
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04138
  - 0.07675
  - 0.06125
  position:
  - 0.70068
  - 0.04198
  yaw: 0.03121
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04078
  - 0.05486
  - 0.05658
  position:
  - 0.64814
  - 0.08651
  yaw: 1.602
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03136
  - 0.07475
  - 0.05734
  position:
  - 0.60357
  - 0.03627
  yaw: -3.11039
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.04443
  - 0.05404
  - 0.05863
  position:
  - 0.70722
  - 0.14642
  yaw: -1.47897
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
