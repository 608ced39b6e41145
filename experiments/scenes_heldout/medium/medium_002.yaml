format: prompted-explore/scene-v1
name: medium_002
occlusion: medium
blocks:
- name: target
  size:
  - 0.05389
  - 0.05389
  - 0.05395
  position:
  - 0.63565
  - 0.077
  yaw: -0.09187
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.0387
  - 0.07946
  - 0.06834
  position:
  - 0.62998
  - 0.02334
  yaw: -1.66266
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03614
  - 0.0798
  - 0.06373
  position:
  - 0.6396
  - 0.13408
  yaw: 1.47893
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.05506
  - 0.0769
  - 0.05277
  position:
  - 0.60777
  - -0.14563
  yaw: 1.46343
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.04726
  - 0.0307
  - 0.05963
  position:
  - 0.66791
  - -0.08559
  yaw: -1.15982
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
