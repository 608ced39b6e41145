# Eq. (1) of the paper (training only), as first calibrated (the "hard variant" of Table I in
# experiments/results/archive/paper_world_v0/): its push bonus (up to 0.33 per episode) outweighs a grasp attempt
# (cost 0.02) while grasps rarely succeed, and the no-LLM policy collapsed into pushing. docs/calibration.md.
name: push_first_v0
enabled: true
lambda_0: 0.2      # early-push bonus weight at tau = 0
tau_cut: 3.0       # the bonus decays to 0 over this many primitives
n_push: 2          # only the first N_push pushes of an episode earn it
kappa_0: 0.02      # cost of every grasp attempt
kappa_tax: 0.1     # extra cost once B_grasp attempts were made
b_grasp: 2
w_time: 1.0
lambda_time: 0.01  # per-step time penalty ...
eta: 1.0           # ... growing with tau / T_max
t_max: ${env.task.max_primitives}
w_ws: 0.1          # weight of phi_ws (blocks that left the workspace)
push_bonus: early  # every push earns the bonus while it lasts (Eq. (1) as printed)
