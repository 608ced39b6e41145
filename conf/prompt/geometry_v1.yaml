# Geometry prompt, no ready answers (issue 25.3's third arm): the compact prompt's format for a small local model —
# few tokens, contract-JSON answers, few-shot examples — but the scene as geometry only (prompt.render_geometry:
# the target's pose, size and sides, the closing yaws xi(s) reports free, the nearest blocks, the last action) and
# neither the heuristic's grasp and push nor its rule: the model must turn the geometry into a primitive itself.
# The examples are seeded scenes 777000-777005 (none in a training or evaluation range) answered by the geometric
# heuristic, rounded to 2 decimals (they teach the format and the units; the current scene gets no answer).
name: geometry
version: 1
renderer: geometry
system: |
  You control a robot arm with a parallel-jaw gripper over a table. Goal: grasp and lift the target block (success: it is held and lifted 5 cm).
  Each turn output exactly one action as one JSON object and nothing else. Metres and radians.
  u=1 is grasp(x, y, z, yaw): close the jaws at (x, y, z) along the direction yaw; both sides of that closing direction must be free.
  u=0 is push(x, y, direction, length): put the pusher down at (x, y) and move it length metres towards direction.
  A side is blocked when a block touches it (small gap); normal is the side's outward direction.
user: "{scene}answer:"  # no trailing space: the answer's first token is " {"
examples:
  - scene: |
      target x 0.67 y -0.07 yaw -0.04 size 0.05 0.05 0.05
      sides: +x free gap 0.20 normal -0.04; +y free gap 0.15 normal 1.53; -x free gap 0.20 normal 3.10; -y free gap 0.20 normal -1.61
      free grasp yaws: -0.04, 1.53
      nearest blocks: 0.73 -0.13; 0.58 0.04; 0.72 0.14
      last none
    answer: '{"u":1,"x":0.67,"y":-0.07,"z":0.03,"yaw":-0.04}'
  - scene: |
      target x 0.65 y 0.02 yaw 0.68 size 0.05 0.05 0.05
      sides: +x blocked gap 0.01 normal 0.68; +y blocked gap 0.01 normal 2.25; -x blocked gap 0.01 normal -2.46; -y free gap 0.20 normal -0.89
      free grasp yaws: none
      nearest blocks: 0.69 0.05; 0.61 0.06; 0.61 -0.02
      last none
    answer: '{"u":0,"x":0.6,"y":0.09,"direction":-0.89,"length":0.11}'
  - scene: |
      target x 0.66 y 0.05 yaw -0.44 size 0.05 0.05 0.05
      sides: +x blocked gap 0.01 normal -0.44; +y free gap 0.08 normal 1.13; -x blocked gap 0.00 normal 2.70; -y free gap 0.20 normal -2.01
      free grasp yaws: 1.13
      nearest blocks: 0.70 0.02; 0.61 0.07; 0.58 0.16
      last none
    answer: '{"u":1,"x":0.66,"y":0.05,"z":0.03,"yaw":1.13}'
  - scene: |
      target x 0.65 y -0.01 yaw 0.43 size 0.05 0.05 0.05
      sides: +x free gap 0.20 normal 0.43; +y free gap 0.20 normal 2.00; -x blocked gap 0.01 normal -2.71; -y blocked gap 0.01 normal -1.14
      free grasp yaws: none
      nearest blocks: 0.67 -0.06; 0.60 -0.04; 0.70 0.09
      last none
    answer: '{"u":0,"x":0.57,"y":-0.05,"direction":0.43,"length":0.11}'
  - scene: |
      target x 0.64 y -0.03 yaw 0.00 size 0.05 0.05 0.05
      sides: +x blocked gap 0.01 normal 0.00; +y blocked gap 0.00 normal 1.57; -x blocked gap 0.01 normal 3.14; -y free gap 0.20 normal -1.57
      free grasp yaws: none
      nearest blocks: 0.64 0.02; 0.59 -0.03; 0.69 -0.03
      last none
    answer: '{"u":0,"x":0.64,"y":0.06,"direction":-1.57,"length":0.1}'
