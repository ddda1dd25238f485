# Z-shape study with 3 new random static obstacles (paper Sec. IV-A-1a, Fig. 4 left):
# one in each leg, 50 trials. Three goals, one at the end of each leg.
map:
  # Z-shape: three legs joined by square corners; route centre line 7 + 8 + 7 = 22 m.
  #   top leg    y in [6.5, 9.5]   width 3.0 m, x from -1.5 to 8.25
  #   middle leg x in [5.75, 8.25] width 2.5 m, y from 9.5 down to -1.5
  #   bottom leg y in [-1.5, 1.5]  width 3.0 m, x from 5.75 to 15.5
  bounds: {min: [-2.0, -2.0], max: [16.0, 10.0]}
  walls:
    - [[-1.5, 9.5], [8.25, 9.5], [8.25, 1.5], [15.5, 1.5], [15.5, -1.5],
       [5.75, -1.5], [5.75, 6.5], [-1.5, 6.5], [-1.5, 9.5]]
  grid_resolution: 0.05
robot:
  start: [0.0, 8.0, 0.0]
  radius: 0.177
  wheel_separation: 0.23
  max_v: 0.7
  max_omega: 3.14159
  max_acc_v: 1.0
  max_acc_omega: 2.0
goals:
  points: [[7.0, 8.0], [7.0, 0.0], [14.0, 0.0]]   # end of each leg
  tolerance: 0.3
time_limit_s: 120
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
randomization:
  start_xy: 0.1
  start_theta: 0.05
  keep_clear: 1.0        # spawned shapes stay 1 m from the start and the goals
  min_gap: 0.5           # and leave at least this gap to walls and each other (robot is 0.354 m wide)
  max_attempts: 5000
  spawn:                 # new obstacles, NOT in the known map; circles and boxes
    - {name: top,    min: [1.0, 6.8], max: [6.0, 9.2], count: 1, circle_fraction: 0.5, radius: [0.15, 0.35], side: [0.3, 0.6]}
    - {name: middle, min: [6.0, 1.0], max: [8.0, 7.0], count: 1, circle_fraction: 0.5, radius: [0.15, 0.35], side: [0.3, 0.6]}
    - {name: bottom, min: [8.0, -1.2], max: [13.0, 1.2], count: 1, circle_fraction: 0.5, radius: [0.15, 0.35], side: [0.3, 0.6]}

# Batch study (issue 5): read by `sidestep experiment zshape3` and `sidestep reproduce`.
experiment:
  name: zshape3
  trials: 50             # paper Sec. IV-A-1a: 50 trials per obstacle count
  methods: [proposed]
  seed: 1                # base seed of the per-trial seeds (bench/experiment/seed.hpp)
  paper:
    text: "Z-shape, 3 new obstacles, 22 m route, 50 trials: all shown runs succeed (no rate given)"
    method: proposed
