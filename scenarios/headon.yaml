# Head-on study (paper Sec. IV-A-2, Fig. 7): the robot starts on the left, its goal is
# 10 m to the right, and a cylinder between them drives toward the robot at
# `obstacles.0.speed` (swept 0.4..1.2 m/s by the experiment; default 0.8). Success means
# reaching the goal within 30 s without touching anything.
# Open area: a 16 m x 12 m walled arena, so the lidar sees a background.
map:
  bounds: {min: [-3.5, -6.5], max: [13.5, 6.5]}
  walls:
    - [[-3, -6], [13, -6], [13, 6], [-3, 6], [-3, -6]]
  grid_resolution: 0.05
robot:
  start: [0.0, 0.0, 0.0]   # [x, y, theta]
  radius: 0.177            # Turtlebot-2 footprint
  wheel_separation: 0.23
  max_v: 0.7               # paper: robot 0.7 m/s
  max_omega: 3.14159
  max_acc_v: 1.0
  max_acc_omega: 2.0
goals:
  points: [[10.0, 0.0]]
  tolerance: 0.3
time_limit_s: 30           # paper: 30 s
lidar:
  fov_deg: 270
  increment_deg: 0.36
  range_min: 0.02
  range_max: 20.0
  rate_hz: 10
  noise_sigma: 0.01
  dropout_prob: 0.0
physics:
  rate_hz: 100
  velocity_iterations: 8
  position_iterations: 3
obstacles:
  - shape: cylinder
    radius: 0.3
    path: [[8.0, 0.0], [-2.5, 0.0]]   # toward the robot, stops near the left wall
    speed: 0.8
    at_end: stop
randomization:
  start_xy: 0.1          # +-0.1 m
  start_theta: 0.05      # +-0.05 rad
  lateral_offset: 0.2    # obstacle path shifted +-0.2 m sideways
  timing_offset_s: 0.5   # obstacle starts 0..0.5 s late

# Batch study (issue 5): read by `sidestep experiment headon` and `sidestep reproduce`.
experiment:
  name: headon
  trials: 200            # paper Sec. IV-A-2: 200 runs per method per obstacle speed
  methods: [proposed, baseline]
  seed: 1
  sweep:
    key: obstacles.0.speed   # applied as --set obstacles.0.speed=V
    label: speed
    unit: m/s
    values: "0.4:1.2:0.1"    # 9 speeds
  paper:
    text: "head-on obstacle 0.4-1.2 m/s, robot 0.7 m/s, 30 s limit, 200 trials per speed per method: proposed 91.12 % overall; \"outperforms the baseline by 40.5 %\""
    method: proposed
    success_rate: 0.9112
    margin: 0.405
    margin_over: baseline
