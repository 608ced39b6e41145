# Attribution arm "the LLM without ready answers" (issue 25.3): the embedded model given the whole scene
# abstraction (prompt full_v1: xi(s) as JSON, the primitives' schema, no candidates, no rule, no examples) —
# everything the compact prompt computes for it (blocked sides, the heuristic's grasp and clearing push) it must
# work out itself. Same decoder (greedy, key constraint). experiment=llm_sac_shaping proposer=embedded_no_candidates
defaults:
  - embedded
  - _self_
prompt: full_v1
