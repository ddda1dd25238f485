# Generalization suite (issue 12): a person crosses the robot's line at 90 degrees. The robot
# drives from (0, 0) to (10, 0) in a 16 m x 12 m walled arena; the walker waits 4 m to the side
# of the line at x = 5 and starts when the robot comes within 5.1 m of it, so at 0.9 m/s (the
# middle of the sweep) both reach (5, 0) together; slower walkers cross just after the robot
# would pass, faster ones just before: every speed forces an avoidance.
map:
  bounds: {min: [-3.5, -6.5], max: [13.5, 6.5]}
  walls:
    - [[-3, -6], [13, -6], [13, 6], [-3, 6], [-3, -6]]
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
time_limit_s: 40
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
    route: [[5.0, -4.0], [5.0, 5.5]]
    speed: 0.9
    trigger_distance: 5.1  # robot 3.1 m before (5, 0) when it starts: 4 m / 0.9 m/s = 3.1 m / 0.7 m/s
    at_end: stop
experiment:
  name: crossing
  trials: 50
  methods: [proposed, baseline]
  seed: 1
  sweep:
    key: people.0.speed
    label: speed
    unit: m/s
    values: "0.4:1.4:0.2"
