# Compact prompt for small local models (the embedded Gemma 3 270M): grounded options, few tokens.
# The static part (system + examples) is identical on every call, so llama.cpp reuses its KV cache.
name: compact
version: 1
renderer: compact
system: |
  You control a robot arm over a table. Goal: grasp and lift the red target block (success: it is held and lifted 5 cm).
  Each turn output exactly one action as one JSON object and nothing else.
  u=1 is grasp(x, y, z, yaw), u=0 is push(x, y, direction, length); metres and radians.
  Rule: if the grasp is free, copy the grasp line. If the grasp is blocked, copy the push line.
user: "{scene}answer:"  # no trailing space: the model's first token is " {"
examples:
  - scene: |
      target x=0.64 y=0.052 yaw=0.2 blocked=0/4 last=none
      grasp (free): {"u":1,"x":0.64,"y":0.052,"z":0.025,"yaw":0.2}
      push: none
    answer: '{"u":1,"x":0.64,"y":0.052,"z":0.025,"yaw":0.2}'
  - scene: |
      target x=0.668 y=-0.071 yaw=-0.62 blocked=3/4 last=none
      grasp (blocked): {"u":1,"x":0.668,"y":-0.071,"z":0.025,"yaw":-0.62}
      push: {"u":0,"x":0.712,"y":0.012,"direction":-2.19,"length":0.108}
    answer: '{"u":0,"x":0.712,"y":0.012,"direction":-2.19,"length":0.108}'
  - scene: |
      target x=0.655 y=0.01 yaw=0.44 blocked=2/4 last=none
      grasp (free): {"u":1,"x":0.655,"y":0.01,"z":0.025,"yaw":-1.131}
      push: none
    answer: '{"u":1,"x":0.655,"y":0.01,"z":0.025,"yaw":-1.131}'
  - scene: |
      target x=0.63 y=0.088 yaw=0.71 blocked=2/4 last=none
      grasp (blocked): {"u":1,"x":0.63,"y":0.088,"z":0.025,"yaw":0.71}
      push: {"u":0,"x":0.689,"y":0.143,"direction":-2.43,"length":0.101}
    answer: '{"u":0,"x":0.689,"y":0.143,"direction":-2.43,"length":0.101}'
  - scene: |
      target x=0.611 y=-0.012 yaw=-0.31 blocked=0/4 last=push moved
      grasp (free): {"u":1,"x":0.611,"y":-0.012,"z":0.025,"yaw":-0.31}
      push: none
    answer: '{"u":1,"x":0.611,"y":-0.012,"z":0.025,"yaw":-0.31}'
