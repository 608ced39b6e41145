# PushGrasp-v0 settings (prompted_explore.envs.env.EnvConfig); every key is checked by the env.
# Action frame, push parameterisation, observation scaling and blocked grasps as calibrated (docs/calibration.md); the first
# setting: env=push_grasp_world; the calibrated env of 0a6226a (blocked grasps close): env=push_grasp_close;
# offset pushes (96a2ef0): env=push_grasp_offset; polar pushes without side rows (6bbf7d5): env=push_grasp_polar.
# Units: metres, radians, seconds, newtons. Timeouts are simulation steps.
sim:
  time_step: 0.004166666666666667   # 1/240 s
  solver_iterations: 10
task:
  success_height: 0.05      # target's lowest point above the table for success
  success_reward: 1.0       # r_task
  workspace_penalty: 0.1    # per block leaving the manipulable workspace (once per block)
  max_primitives: 10        # T_max
sampler:
  mix: {low: 0.3333, medium: 0.3333, high: 0.3334}   # training occlusion mix
motion:
  guard_force: 8.0          # N: guarded descents stop above this contact force
  settle_max_steps: 60
  blocked_grasp: abort      # close | abort: what a grasp does when its guarded descent lands on a block (envs/primitives.py)
action:                   # envs/action_frame.py: where an action's positions are measured from
  frame: target             # world | target (grasp/push positions as offsets from the target block)
  grasp_radius: 0.04        # m: reach of the grasp-centre offsets (target frame)
  push_radius: 0.12         # m: reach of the push-start offsets (target frame)
  push_direction: world     # world | bearing (target frame: deviation from the bearing to the target)
  push_start: polar         # offset | polar (target frame: push start at an angle and distance around the target; c31)
  polar_distance: [0.05, 0.15]  # m: push-start distance range (polar)
  polar_deviation: 0.5236   # rad: +- direction band around the bearing to the target (polar)
observation:
  scaling: none             # none (metres) | affine (fixed map to ~[-1, 1]) | affine_target (envs/observation.py)
  sides: true               # append the target's side gaps and blocked flags (the abstraction's summary; c32 at paper scale)
scene_files: []             # files/directories of scene files to draw episodes from instead of sampling
