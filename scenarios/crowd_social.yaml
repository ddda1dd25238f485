# Generalization suite (issue 12): the small crowd of crowd.yaml, but every walker reacts (social
# force, pedsim parameters): they give way to each other and to the robot. Same routes:
# two crossing, two oncoming, one ahead, one pacing, one standing (scripted: it never moves).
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
  - {model: legs, route: [[3.5, -4.5], [3.5, 5.0]], speed: 0.8, trigger_distance: 5.0, behaviour: social_force} # crossing, +y
  - {model: legs, route: [[7.0, 4.5], [7.0, -5.0]], speed: 0.7, trigger_distance: 6.0, behaviour: social_force} # crossing, -y
  - {model: legs, route: [[11.0, 0.5], [-2.0, 0.5]], speed: 0.6, behaviour: social_force} # oncoming
  - {model: legs, route: [[12.0, -0.8], [-2.0, -0.8]], speed: 0.9, behaviour: social_force} # oncoming
  - {model: legs, route: [[2.0, 0.3], [12.0, 0.3]], speed: 0.3, behaviour: social_force} # ahead, same way
  - {model: legs, route: [[5.5, -2.0], [5.5, 2.0]], speed: 0.5, at_end: loop, behaviour: social_force} # pacing across
  - {model: legs, route: [[8.5, -0.9]], speed: 0.0, heading: 1.5708} # standing (scripted)
experiment:
  name: crowd_social
  trials: 50
  methods: [proposed, baseline]
  seed: 1
