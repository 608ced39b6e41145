# Eq. (1) of the paper (training only). The paper gives no values; these are ours, recalibrated
# (docs/calibration.md): the push bonus pays at most 0.05 per episode, a grasp attempt costs 0.01, so a
# push beats a grasp only when the grasp's success chance is below ~6 % (a blocked target), and the
# policy cannot earn more by pushing than by lifting (reward 1). The first calibration: push_first_v0.
name: push_first
enabled: true
lambda_0: 0.05     # early-push bonus weight at tau = 0
tau_cut: 3.0       # the bonus decays to 0 over this many primitives
n_push: 1          # only the first N_push pushes of an episode earn it
kappa_0: 0.01      # cost of every grasp attempt
kappa_tax: 0.05    # extra cost once B_grasp attempts were made
b_grasp: 2
w_time: 1.0
lambda_time: 0.01  # per-step time penalty ...
eta: 1.0           # ... growing with tau / T_max
t_max: ${env.task.max_primitives}
w_ws: 0.1          # weight of phi_ws (blocks that left the workspace)
