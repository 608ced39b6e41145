format: prompted-explore/scene-v1
name: medium_008
occlusion: medium
blocks:
- name: target
  size:
  - 0.05376
  - 0.05376
  - 0.04946
  position:
  - 0.63964
  - 0.06813
  yaw: 0.413
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.04124
  - 0.08287
  - 0.05695
  position:
  - 0.6604
  - 0.01935
  yaw: -1.1578
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.04278
  - 0.07563
  - 0.05905
  position:
  - 0.61263
  - 0.12111
  yaw: 1.98379
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.04063
  - 0.05197
  - 0.04
  position:
  - 0.72085
  - -0.07419
  yaw: 3.08916
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.03839
  - 0.0548
  - 0.05705
  position:
  - 0.6819
  - 0.15852
  yaw: 0.72448
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.03936
  - 0.0635
  - 0.05784
  position:
  - 0.62595
  - -0.13818
  yaw: -1.62171
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
