# Stress study (issue 11 section 7): the head-on scene of scenarios/headon.yaml under an
# actuation delay and a shorter lidar, for both stacks. 3 speeds x 4 delays x 3 ranges =
# 36 conditions x 2 methods x 50 trials = 3,600 trials. Run by `sidestep reproduce --extended`.
experiment:
  name: headon_stress
  scenario: headon.yaml    # the scene; every condition applies its axis values to it as --set
  trials: 50               # per method per condition
  methods: [proposed, baseline]
  seed: 1
  sweep:
    - {key: obstacles.0.speed, label: speed, unit: m/s, values: [0.4, 0.8, 1.2]}
    - {key: delays.actuation_s, unit: s, values: [0, 0.1, 0.2, 0.3]}
    - {key: lidar.range_max, unit: m, values: [3, 5, 20]}
