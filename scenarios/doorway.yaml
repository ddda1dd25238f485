# Generalization suite (issue 12): a person comes through a doorway toward the robot. Two
# 8 m x 8 m rooms share a wall at x = 5 with a 0.9 m door at y = 0; the robot goes from room A
# (0, 0) to room B (10, 0); a walker starts in room B at (9, 0) when the robot is 8 m from it
# and walks through the door toward room A at 0.8 m/s, so both reach the door together.
map:
  bounds: {min: [-3.5, -4.5], max: [13.5, 4.5]}
  walls:
    - [[-3, -4], [13, -4], [13, 4], [-3, 4], [-3, -4]]
    - [[5, -4], [5, -0.45]]
    - [[5, 0.45], [5, 4]]
  grid_resolution: 0.05
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.177
  max_v: 0.7
  max_omega: 3.14159
  max_acc_v: 1.0
  max_acc_omega: 2.0
goals:
  points: [[10.0, 0.0]]
  tolerance: 0.3
time_limit_s: 60
lidar:
  fov_deg: 270
  increment_deg: 0.36
  range_min: 0.02
  range_max: 20.0
  rate_hz: 10
  noise_sigma: 0.01
physics:
  rate_hz: 100
randomization:
  start_xy: 0.1
  start_theta: 0.05
  timing_offset_s: 0.5
people:
  - model: legs
    route: [[9.0, 0.0], [5.0, 0.0], [1.0, 1.5]]
    speed: 0.8
    trigger_distance: 8.0
    at_end: stop
experiment:
  name: doorway
  trials: 50
  methods: [proposed, baseline]
  seed: 1
