format: prompted-explore/scene-v1
name: low_000
occlusion: low
blocks:
- name: target
  size:
  - 0.05
  - 0.05
  - 0.04535
  position:
  - 0.65086
  - -0.05487
  yaw: -0.33033
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03947
  - 0.06747
  - 0.05867
  position:
  - 0.71026
  - 0.05158
  yaw: 1.57955
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.05122
  - 0.05138
  - 0.05936
  position:
  - 0.60327
  - 0.02543
  yaw: 0.65871
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03876
  - 0.03591
  - 0.05895
  position:
  - 0.68519
  - 0.13014
  yaw: 1.37948
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
