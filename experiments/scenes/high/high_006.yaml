format: prompted-explore/scene-v1
name: high_006
occlusion: high
blocks:
- name: target
  size:
  - 0.0462
  - 0.0462
  - 0.04972
  position:
  - 0.63109
  - -0.07412
  yaw: 0.66013
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04334
  - 0.07253
  - 0.06222
  position:
  - 0.60199
  - -0.03259
  yaw: 2.23093
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04443
  - 0.05624
  - 0.05586
  position:
  - 0.58505
  - -0.11257
  yaw: -2.48146
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.0422
  - 0.07606
  - 0.06183
  position:
  - 0.66415
  - -0.11727
  yaw: -0.91066
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.03761
  - 0.0775
  - 0.04357
  position:
  - 0.61471
  - 0.05925
  yaw: -2.50699
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.04046
  - 0.03727
  - 0.04794
  position:
  - 0.67976
  - 0.14724
  yaw: -1.31248
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block6
  size:
  - 0.04436
  - 0.03034
  - 0.05409
  position:
  - 0.6891
  - 0.0865
  yaw: 2.22216
  color:
  - 0.3
  - 0.7
  - 0.75
  - 1.0
  mass: 0.1
  target: false
