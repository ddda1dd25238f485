# The crowd benchmark's hall (issue 14): 30 m x 24 m, no fixtures, the robot crossing it
# along y = 12 for up to 30 s (about 21 m of the 28 m). A trial ends early at a collision: the
# walkers follow their routes and do not avoid the robot (BM_Hall's sim_s counter says how long).
# bench/benchmarks/bm_hall.cpp adds N walkers on looping routes.
map:
  bounds: {min: [-1.0, -1.0], max: [31.0, 25.0]}
  walls:
    - [[0.0, 0.0], [30.0, 0.0], [30.0, 24.0], [0.0, 24.0], [0.0, 0.0]]
  grid_resolution: 0.05
robot:
  start: [1.5, 12.0, 0.0]
goals:
  points: [[29.0, 12.0]]
  tolerance: 0.3
time_limit_s: 30
