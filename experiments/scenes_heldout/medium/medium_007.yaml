format: prompted-explore/scene-v1
name: medium_007
occlusion: medium
blocks:
- name: target
  size:
  - 0.04504
  - 0.04504
  - 0.04861
  position:
  - 0.63872
  - -0.06542
  yaw: 0.50641
  color:
  - 0.85
  - 0.12
  - 0.1
  - 1.0
  mass: 0.1
  target: true
- name: block1
  size:
  - 0.03196
  - 0.06042
  - 0.06007
  position:
  - 0.61802
  - -0.02495
  yaw: 2.07721
  color:
  - 0.2
  - 0.45
  - 0.8
  - 1.0
  mass: 0.1
  target: false
- name: block2
  size:
  - 0.03953
  - 0.0667
  - 0.05696
  position:
  - 0.59288
  - -0.08884
  yaw: -2.63518
  color:
  - 0.25
  - 0.65
  - 0.3
  - 1.0
  mass: 0.1
  target: false
- name: block3
  size:
  - 0.03609
  - 0.05389
  - 0.04122
  position:
  - 0.58024
  - 0.06388
  yaw: -1.54113
  color:
  - 0.95
  - 0.75
  - 0.15
  - 1.0
  mass: 0.1
  target: false
- name: block4
  size:
  - 0.05224
  - 0.04899
  - 0.05354
  position:
  - 0.6779
  - 0.14341
  yaw: 1.21824
  color:
  - 0.55
  - 0.35
  - 0.7
  - 1.0
  mass: 0.1
  target: false
- name: block5
  size:
  - 0.03396
  - 0.06413
  - 0.04489
  position:
  - 0.58482
  - 0.14216
  yaw: -1.63419
  color:
  - 0.95
  - 0.5
  - 0.15
  - 1.0
  mass: 0.1
  target: false
