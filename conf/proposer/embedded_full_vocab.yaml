# The embedded default on the full (unpruned) vocabulary, for comparison (README: pruned vocabulary).
defaults:
  - embedded
  - _self_
embedded:
  pruned_vocab: false
