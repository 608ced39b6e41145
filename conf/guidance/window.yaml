# Guidance window: epsilon annealed linearly from eps0 to 0 over the first t_guide env steps.
# t_guide follows the budget (paper: 5,000, the paper's window; quick: 500); sweep it with guidance.t_guide=...
name: window
t_guide: ${budget.t_guide}
eps0: 1.0
schedule: linear   # linear | exponential | step | constant (guidance/schedule.py)
decay_to: 0.01     # schedule=exponential: the share of eps0 left at t_guide
steps: 4           # schedule=step: eps0 halves at each of this many equal stages
