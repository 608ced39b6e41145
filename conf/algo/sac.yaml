# SAC (stable-baselines3), shared by every method: only collection (LLM mixing) differs.
name: sac
learning_rate: 3.0e-4
buffer_size: 100000
batch_size: 256
learning_starts: 500
gamma: 0.9         # docs/calibration.md (c12_gamma09): with 0.95 a needless push cost too little and Eq. (1) drifted into pushing
tau: 0.005
train_freq: 1
gradient_steps: 1
net_arch: [256, 256]
ent_coef: 0.01     # fixed temperature (docs/calibration.md): SB3's automatic one (target entropy -9) kept
                   # alpha at 0.2-0.9, worth more than the task reward of 1; "auto" restores it
target_entropy: auto  # used only with ent_coef=auto: "auto" = -dim(A) = -9, or a number
torch_threads: 1   # measured: 2 threads were ~10x slower on this 2-core machine
