format: prompted-explore/scene-v1
name: medium_008
occlusion: medium
blocks:
- name: target
  size:
  - 0.05358
  - 0.05358
  - 0.05184
  position:
  - 0.62944
  - -3.0e-05
  yaw: -0.66961
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04425
  - 0.08373
  - 0.06326
  position:
  - 0.66383
  - 0.04339
  yaw: 0.90119
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03461
  - 0.078
  - 0.06478
  position:
  - 0.59545
  - -0.04608
  yaw: -2.2404
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03723
  - 0.06654
  - 0.05438
  position:
  - 0.57532
  - -0.1798
  yaw: 1.24802
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.03966
  - 0.06581
  - 0.05941
  position:
  - 0.72227
  - 0.16626
  yaw: -0.4304
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.03415
  - 0.04708
  - 0.04994
  position:
  - 0.63356
  - 0.14853
  yaw: 1.92162
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
