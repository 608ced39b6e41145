# PushGrasp-v0 settings (prompted_explore.envs.settings.EnvConfig): the one place the environment's values live.
# gymnasium.make("PushGrasp-v0") without a config builds exactly this file (envs/settings.default_settings); every key
# is required and checked by the env. Action frame, push parameterisation, observation scaling and blocked grasps as
# calibrated (docs/calibration.md); the first setting: env=push_grasp_world; the calibrated env of 0a6226a (blocked
# grasps close): env=push_grasp_close; offset pushes (96a2ef0): env=push_grasp_offset; polar pushes without side rows
# (6bbf7d5): env=push_grasp_polar.
# Units: metres, radians, seconds, newtons. Timeouts are simulation steps.
# The keys from sim.gravity to render_height below were the dataclasses' defaults until 2026-12-17; a run that keeps
# them hashes as before (core/run_identity.IMPLICIT_ENV_UNTIL_2026_12_17).
sim:
  time_step: 0.004166666666666667   # 1/240 s
  solver_iterations: 10     # ~3x faster than PyBullet's 50 and grasps just as well here
  gravity: -9.81
  gui: false                # render_mode="human" turns it on
  table_x: [0.2, 0.95]      # table-top rectangle, world frame (the robot base stands at the origin)
  table_y: [-0.45, 0.45]
robot:                      # gains, forces and speeds of the arm and gripper
  finger_open: 0.24         # rad: finger joint angle of the open jaw (~8.8 cm between tips)
  finger_closed: 0.0
  finger_force: 8.0         # N·m on each finger joint
  tip_force: 4.0
  arm_force: 300.0
  position_gain: 0.25
  max_joint_velocity: 2.0
  tool_above_tips: 0.015    # m: the tool point sits this far above the fingertip ends
  waypoint_spacing: 0.015   # m: Cartesian spacing of IK waypoints on physical moves
task:
  success_height: 0.05      # target's lowest point above the table for success
  success_reward: 1.0       # r_task
  workspace_penalty: 0.1    # per block leaving the manipulable workspace (once per block)
  max_primitives: 10        # T_max
sampler:                    # ranges of the scene sampler
  target_size: [0.045, 0.055]
  target_x: [0.625, 0.675]
  target_y: [-0.08, 0.08]
  neighbour_gap: [0.004, 0.015]          # face-to-neighbour gap of a blocking block
  neighbour_thickness: [0.03, 0.045]
  neighbour_overhang: [0.008, 0.018]     # beyond each end of the face
  block_height: [0.04, 0.06]
  neighbour_extra_height: [0.006, 0.015] # blocking neighbours stand taller, so fingers landing on them cannot pinch the target
  distractors: [1, 3]                    # extra clutter blocks that do not block the target
  mix: {low: 0.3333, medium: 0.3333, high: 0.3334}   # training occlusion mix
occlusion:                  # jaw geometry that defines "blocked"
  jaw_open_gap: 0.09        # matches robot.finger_open
  finger_thickness: 0.02
motion:
  descend_speed: 0.5
  lift_speed: 0.8
  push_speed: 0.35
  guard_force: 8.0          # N: guarded descents stop above this contact force
  approach_clearance: 0.008
  push_height: 0.025
  lift_height: 0.1
  close_steps: 24
  release_steps: 12
  settle_max_steps: 60
  settle_speed: 0.02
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
render_width: 320           # rgb_array frames (the episode GIF)
render_height: 240
