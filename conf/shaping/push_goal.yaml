# Eq. (1) with a goal-conditioned push indicator (an extension, reported beside Eq. (1), never in its
# place; shaping/push_first.py): the early-push bonus is paid only for a push that frees a closing axis
# of a target that had none (Xu et al. 2021 pay a push only when it raises the target's grasp affordance).
# lambda_0 0.2 (ten times Eq. (1)'s): it cannot be farmed (once per episode, only when the target was
# ungraspable), and it stays below the lift it makes possible (1.0), so it only adds credit to the push.
defaults:
  - push_first
  - _self_
name: push_goal
push_bonus: unblocking
lambda_0: 0.2
