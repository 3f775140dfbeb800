# The layout of the recorded gamepad sessions (docs/realism.md), moved into the MICO's workspace:
# the recorded start (0.30, -0.025, 0.50) m and goals g0 (0.65, 0.00, 0.35), g1 (0.70, -0.05, 0.35)
# are out of the MICO's reach, so the start is the Kinova home end-effector position
# (0.2149, -0.2036, 0.4187) and each goal keeps its offset from the start: g0 = start +
# (0.35, 0.025, -0.15), g1 = start + (0.40, -0.025, -0.15). The goals have the home orientation,
# so a reach is translation only, as on the gamepad. Speeds: 0.05 m/s per axis at full
# deflection, the recorded gamepad's. Assistance as the recording's (docs/realism.md): its arm
# moved at ~0.045 m/s toward its most probable goal whether or not the person pushed, with about
# a third of a push's own velocity on top; so the blend reaches alpha = 0.65 at any confidence
# above 0.05, and the autonomy command's speed limit is 0.07 m/s (0.65 x 0.07 = 0.0455 m/s).
name: cr5-layout
description: "Two goals 7 cm apart, reached from the home position with a gamepad-like joystick"
trial:
  dt: 0.01
  time_limit_s: 40
  seed: 1
world:
  table: {size: [1.2, 1.6, 0.05], position: [0.35, 0, -0.025]}
goals:
  - name: g0
    position: [0.5649, -0.1786, 0.2687]
    orientation: [0.550211, 0.644305, 0.320657, 0.42346]
  - name: g1
    position: [0.6149, -0.2286, 0.2687]
    orientation: [0.550211, 0.644305, 0.320657, 0.42346]
robot:
  start: home
interface:
  type: joystick
  max_linear: 0.05
  max_angular: 0.5
operator:
  profile: calibrated-gamepad
  model: submovement
  intent:
    change_probability: 0
inference:
  delta: 0.1
  beta: 1.0
  delta1: 0.0
  delta2: 0.05
  delta3: 0.65
assistance:
  estimator: rbii-2
  max_linear: 0.07
planner:
  name: straight-line
