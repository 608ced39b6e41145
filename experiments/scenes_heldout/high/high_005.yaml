format: prompted-explore/scene-v1
name: high_005
occlusion: high
blocks:
- name: target
  size:
  - 0.05098
  - 0.05098
  - 0.05017
  position:
  - 0.63173
  - 0.07208
  yaw: -0.12781
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03962
  - 0.07516
  - 0.06276
  position:
  - 0.68176
  - 0.06783
  yaw: -0.12781
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03014
  - 0.05785
  - 0.05663
  position:
  - 0.63634
  - 0.12028
  yaw: 1.44298
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03966
  - 0.08303
  - 0.06364
  position:
  - 0.57893
  - 0.07959
  yaw: 3.01378
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.0589
  - 0.03284
  - 0.04108
  position:
  - 0.6795
  - -0.15337
  yaw: 1.01539
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
