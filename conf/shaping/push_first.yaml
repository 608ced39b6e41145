# Eq. (1) of the paper (training only). The paper gives no values; these are ours, recalibrated
# (docs/calibration.md). A needless push (one before a grasp that would have succeeded with chance p)
# delays the reward by a step, which costs (1 - gamma) p = 0.1 p at gamma 0.9; the bonus net of the
# time term (0.02 - 0.002) stays below that for p >= 0.2, so it pays for a push only where a grasp is
# unlikely to work. Calibration variants c11_light / c12_gamma09; the bonus of 0.05 (c5) and the
# first setting (push_first_v0, 0.2 for two pushes) drifted into pushing.
name: push_first
enabled: true
lambda_0: 0.02     # early-push bonus weight at tau = 0
tau_cut: 3.0       # the bonus decays to 0 over this many primitives
n_push: 1          # only the first N_push pushes of an episode earn it
kappa_0: 0.005     # cost of every grasp attempt
kappa_tax: 0.01    # extra cost once B_grasp attempts were made
b_grasp: 2
w_time: 1.0
lambda_time: 0.002 # per-step time penalty ...
eta: 1.0           # ... growing with tau / T_max
t_max: ${env.task.max_primitives}
w_ws: 0.1          # weight of phi_ws (blocks that left the workspace)
push_bonus: early  # every push earns the bonus while it lasts (Eq. (1) as printed)
