# Generalization suite (issue 12): a person who stops and goes. Head-on in the walled arena:
# a walker comes toward the robot at 0.8 m/s, walking 2 s and standing 1.5 s in turn, so a
# constant-velocity prediction is wrong half the time.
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
  lateral_offset: 0.2
  timing_offset_s: 0.5
people:
  - model: legs
    route: [[8.0, 0.0], [-2.5, 0.0]]
    speed: 0.8
    at_end: stop
    motion: {profile: stop_and_go, walk_s: 2.0, stop_s: 1.5}
experiment:
  name: stopgo
  trials: 50
  methods: [proposed, baseline]
  seed: 1
