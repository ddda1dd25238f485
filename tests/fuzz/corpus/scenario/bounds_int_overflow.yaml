map:
  bounds: {min: [-3.5, -6.5], max: [2147483647, 6.5]}
  walls:
    - [[-3, -6], [13, -6], [13, 6], [-3, 6], [-3, -6]]
  grid_resolution: 0.05
robot:
  start: [0.0, 0.0, 0.0]
goals:
  points: [[10.0, 0.0]]
time_limit_s: 5
obstacles:
  - path: [[8.0, 0.0], [-2.5, 0.0]]
    speed: 0.8
people:
  - route: [[5.0, 3.0], [5.0, -3.0]]
