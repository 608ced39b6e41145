# PushGrasp-v0 as calibrated up to 0a6226a (experiments/results/archive/paper_close_0a6226a/): a grasp whose
# guarded descent lands on a block closes the jaw there anyway, so repeated grasps clear a pocket and
# the policies solved high scenes with almost no pushes (docs/calibration.md#blocked-grasps-c18c23).
defaults:
  - push_grasp
  - _self_
action:
  push_start: offset   # pushes as x, y offsets from the target, as at 0a6226a
motion:
  blocked_grasp: close
observation:
  sides: false        # no side rows in the observation, as then
