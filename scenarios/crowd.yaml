# Generalization suite (issue 12): a small crowd. The robot crosses a 16 m x 12 m arena from
# (0, 0) to (10, 0) among 7 scripted walkers: two crossing its line (one each way), two
# oncoming, one walking its way ahead, one pacing across the line and one standing beside it.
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
  timing_offset_s: 1.0
people:
  - {model: legs, route: [[3.5, -4.5], [3.5, 5.0]], speed: 0.8, trigger_distance: 5.0}   # crossing, +y
  - {model: legs, route: [[7.0, 4.5], [7.0, -5.0]], speed: 0.7, trigger_distance: 6.0}   # crossing, -y
  - {model: legs, route: [[11.0, 0.5], [-2.0, 0.5]], speed: 0.6}                        # oncoming
  - {model: legs, route: [[12.0, -0.8], [-2.0, -0.8]], speed: 0.9}                      # oncoming
  - {model: legs, route: [[2.0, 0.3], [12.0, 0.3]], speed: 0.3}                         # ahead, same way
  - {model: legs, route: [[5.5, -2.0], [5.5, 2.0]], speed: 0.5, at_end: loop}           # pacing across
  - {model: legs, route: [[8.5, -0.9]], speed: 0.0, heading: 1.5708}                    # standing
experiment:
  name: crowd
  trials: 50
  methods: [proposed, baseline]
  seed: 1
