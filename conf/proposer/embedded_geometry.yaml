# Attribution arm "the LLM without ready answers" (issue 25.3) at the default decoder's cost: the embedded model, its
# default decoding (greedy, drafting, pruned vocabulary, key constraint), and the geometry prompt (geometry_v1: the
# scene as geometry, few-shot examples for the format, no candidate grasp or push, no rule).
#   python experiments/eval_proposer.py --proposers embedded_geometry        # validity and use per scene
#   python -m prompted_explore.train experiment=geometry_sac_shaping budget=paper seed=0   (tagged geometry_sac_shaping)
defaults:
  - embedded
  - _self_
prompt: geometry_v1
