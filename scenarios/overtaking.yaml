# Generalization suite (issue 12): overtaking a slower walker in a 2.5 m corridor. The robot
# drives 18 m down the corridor's centre; a walker 3 m ahead keeps walking the same way at
# 0.3 m/s, 0.2 m off the centre line, blind to the robot (scripted).
map:
  bounds: {min: [-2.0, -2.0], max: [22.0, 2.0]}
  walls:
    - [[-1.0, -1.25], [21.0, -1.25], [21.0, 1.25], [-1.0, 1.25], [-1.0, -1.25]]
  grid_resolution: 0.05
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.177
  max_v: 0.7
  max_omega: 3.14159
  max_acc_v: 1.0
  max_acc_omega: 2.0
goals:
  points: [[18.0, 0.0]]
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
    route: [[3.0, 0.2], [20.5, 0.2]]
    speed: 0.3
    at_end: stop
experiment:
  name: overtaking
  trials: 50
  methods: [proposed, baseline]
  seed: 1
