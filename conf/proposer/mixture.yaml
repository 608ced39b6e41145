# A guide of controlled quality (issue 46): the heuristic's primitive with probability q, otherwise the random
# guide's draw (uniform over the primitive space, validated). q = 0 is the random guide, q = 1 the heuristic guide,
# call for call; the coin and the draws come from the run's seed (+ seed). experiment=mixture_sac_shaping proposer.q=0.5
kind: mixture
q: 0.5
seed: 0
