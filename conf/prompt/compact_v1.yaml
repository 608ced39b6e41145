# Compact prompt for small local models (the embedded Gemma 3 270M): grounded candidates, few tokens.
# The scene renderer (prompt.render_compact) writes the target's blocked sides, the last action and
# two candidates in contract JSON — a grasp of the target along its best axis and the best clearing
# push (geometry from xi(s)). The model decides the mode and writes the answer; numbers have 2
# decimals (1 cm, 0.01 rad) to keep the answer short. The static part (system + examples) is
# identical on every call, so llama.cpp keeps it in its KV cache.
name: compact
version: 1
renderer: compact
system: |
  You control a robot arm over a table. Goal: grasp and lift the red target block (success: it is held and lifted 5 cm).
  Each turn output exactly one action as one JSON object and nothing else.
  u=1 is grasp(x, y, z, yaw), u=0 is push(x, y, direction, length); metres and radians.
  Rule: if the grasp is free, answer the grasp. If the grasp is blocked, answer the push.
user: "{scene}answer:"  # no trailing space: the answer's first token is " {"
examples:
  - scene: |
      blocked sides 0/4, last none
      grasp free: {"u":1,"x":0.64,"y":0.05,"z":0.03,"yaw":0.2}
      push: none
    answer: '{"u":1,"x":0.64,"y":0.05,"z":0.03,"yaw":0.2}'
  - scene: |
      blocked sides 3/4, last none
      grasp blocked: {"u":1,"x":0.67,"y":-0.07,"z":0.03,"yaw":-0.62}
      push: {"u":0,"x":0.71,"y":0.01,"direction":-2.19,"length":0.11}
    answer: '{"u":0,"x":0.71,"y":0.01,"direction":-2.19,"length":0.11}'
  - scene: |
      blocked sides 2/4, last none
      grasp free: {"u":1,"x":0.66,"y":0.01,"z":0.03,"yaw":-1.13}
      push: none
    answer: '{"u":1,"x":0.66,"y":0.01,"z":0.03,"yaw":-1.13}'
  - scene: |
      blocked sides 2/4, last push missed
      grasp blocked: {"u":1,"x":0.63,"y":0.09,"z":0.03,"yaw":0.71}
      push: {"u":0,"x":0.69,"y":0.14,"direction":-2.43,"length":0.1}
    answer: '{"u":0,"x":0.69,"y":0.14,"direction":-2.43,"length":0.1}'
  - scene: |
      blocked sides 1/4, last push moved
      grasp free: {"u":1,"x":0.61,"y":-0.01,"z":0.03,"yaw":-0.31}
      push: {"u":0,"x":0.6,"y":0.07,"direction":-1.62,"length":0.1}
    answer: '{"u":1,"x":0.61,"y":-0.01,"z":0.03,"yaw":-0.31}'
