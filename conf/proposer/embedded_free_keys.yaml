# The embedded default without the key constraint (plain greedy decoding: the model may follow "u":1 with a
# push's keys). Kept for comparison in experiments/eval_proposer.py; the default was chosen there.
defaults:
  - embedded
  - _self_
embedded:
  key_constraint: false
