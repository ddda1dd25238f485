# Z-shape with people (paper Sec. IV-A-1c, Fig. 6): one person walking at 0.5 m/s steps into
# the robot's way in the bottom leg and walks toward it, face to face; standing persons
# (new obstacles, not in the known map) stand in each leg. Robot 0.75 m/s as in the paper.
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
  max_v: 0.75        # the paper sets 0.75 m/s here; the Kobuki itself is limited to 0.7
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
  timing_offset_s: 0.5     # the walker starts 0..0.5 s after its trigger
people:
  - model: legs            # two legs r 0.06 m, 0.2 m apart, step 0.6 s
    route: [[11.5, -1.2], [11.0, 0.0], [6.5, 0.0]]   # steps in from the wall, then head-on
    speed: 0.5
    trigger_distance: 4.0  # starts when the robot comes within 4 m of (11.5, -1.2)
    at_end: stop
  - {model: legs, route: [[3.5, 7.8]], speed: 0.0, heading: 1.5708}   # standing, top leg
  - {model: legs, route: [[7.2, 4.0]], speed: 0.0, heading: 3.1416}   # standing, middle leg
  - {model: legs, route: [[12.8, 0.3]], speed: 0.0, heading: -1.5708} # standing, bottom leg

# Batch study (issue 5): read by `sidestep experiment person` and `sidestep reproduce`.
experiment:
  name: person
  trials: 50             # paper Sec. IV-A-1c: 50 simulations
  methods: [proposed]
  seed: 1
  paper:
    text: "1 walking person at 0.5 m/s + standing persons, robot 0.75 m/s, 50 trials: 47 of 50 succeed (94 %)"
    method: proposed
    success_rate: 0.94
